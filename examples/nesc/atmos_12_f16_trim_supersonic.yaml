# NESC check-case Atmos_12: the F-16 in trimmed, supersonic (Mach 2), straight and level flight for 180 s.
# Verifies: the atmosphere, the air data and the trim at Mach 2.
# Source: NASA/TM-2015-218675 (NESC check-cases, Murri, Jackson, Shelton et al., 2015); the case
# definition compiled in ../shared/refdata/nesc_checkcases/scenarios.json (case Atmos_12) and README.md.
# Original definition (US customary units; SI values below use 1 ft = 0.3048 m exactly):
#   vehicle: F-16 (DAVE-ML package), stability augmentation and autopilot off
#   Earth: WGS-84, rotating; gravity: J2; atmosphere: US 1976; wind: none
#   initial: lat 36.01916667 deg, lon -75.67444444 deg, altitude 30013 ft; velocity relative to
#     the Earth (1414.2136, 1414.2136, 0) ft/s NED (Mach 2.0105), heading 45 deg; trimmed
#   duration 180 s
#   Reference (README): density 8.9026e-4 slug/ft^3, trimmed pitch -0.737..-0.742 deg.
# The package has no Mach effect in its aerodynamics, and its thrust tables end at Mach 1 (held
# beyond: F16_prop.dml's extrapolate="neither"); the tools fly the same package.
# Controller and trim: the controller section at the end of this file.
vehicle: vehicles/f16.yaml
earth:
  model: wgs84
  rotating: true            # omega = 7.292115e-5 rad/s
gravity:
  model: j2
  J2: 1.08262982e-3         # the NESC value (scenarios.json constants.J2_as_used_by_simupy_flight)
atmosphere:
  model: us1976
  temperature_offset_K: 0
initial:
  position: {lat_deg: 36.01916667, lon_deg: -75.67444444, h_m: 9147.9624}   # 30013 ft
  velocity: {ned_mps: [431.05230528, 431.05230528, 0]}   # (1414.2136, 1414.2136, 0) ft/s relative to the Earth
  euler_deg: {roll: 0, pitch: -0.74, yaw: 45}   # pitch: the trim's first guess
  body_rates_dps: {p: 0, q: 0, r: 0, relative_to: ned}
simulation:
  duration_s: 180
  integrator: rk4
  step_s: 0.01
  stop: {at_ground: true, min_h_m: 0}
output:
  rate_hz: 1
controller:                            # the F-16's control law in the loop (docs/scenario_format.md, "A DAVE-ML controller")
  model: daveml
  file: vehicles/F16_S119/F16_control.dml   # sampled at every RK4 step (100 Hz), held over the step
  set:                                 # the law's inputs (file units: kt, ft, deg)
    stabilityAugmentationOn_disc: 0
    autopilotOn_disc: 0
    equivalentAirspeedCommand: 287.8088596   # the file's trimmedKEAS; replaced by the trim's (from_trim)
    altitudeMslCommand: 30013
    trueBaseCourseCommand: 45
    lateralDeviationError: 0
    pilotControl_throttle: 0
    pilotControl_long: 0
    pilotControl_lat: 0
    pilotControl_yaw: 0
  trim:                                # the law's own trim (loop/daveml_law_trim.hpp)
    inputs: [trimmedPilotControl_throttle, trimmedPilotControl_long]
    from_trim: {equivalentAirspeedCommand: equivalentAirspeed}         # hold the trim's equivalent airspeed
