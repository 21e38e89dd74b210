# NESC check-case Atmos_11: the F-16 in trimmed, subsonic, straight and level flight for 180 s.
# Verifies: the atmosphere, the air data and the trim.
# Source: NASA/TM-2015-218675, "Check-Cases for Verification of 6-Degree-of-Freedom Flight Vehicle
# Simulations" (NESC, Murri, Jackson, Shelton et al., 2015); the case definition compiled in
# ../shared/refdata/nesc_checkcases/scenarios.json (case Atmos_11) and README.md.
# Original definition (US customary units; SI values below use 1 ft = 0.3048 m exactly):
#   vehicle: F-16 (DAVE-ML package), stability augmentation and autopilot off
#   Earth: WGS-84, rotating; gravity: J2; atmosphere: US 1976; wind: none
#   initial: lat 36.01916667 deg, lon -75.67444444 deg (10,000 ft above KFFA, field elevation
#     13 ft), altitude 10013 ft; velocity relative to the Earth (400, 400, 0) ft/s NED
#     (565.685 ft/s, 335.15 KTAS), heading 45 deg; trimmed (the F-16 documentation: throttle and
#     longitudinal stick, trimmedPilotControl_throttle and trimmedPilotControl_long)
#   duration 180 s
#   Reference (README): trimmed pitch 2.639-2.643 deg, Mach 0.52507, density 0.00175484 slug/ft^3,
#   speed of sound 1077.352 ft/s; altitude within ~45 ft of 10013 ft over 180 s.
# The trim (as the tools trim, longitudinal only): position, NED velocity, roll 0, yaw 45 deg and
# body rates relative to the local NED 0 as below; the pitch and the control law's trim variables
# trimmedPilotControl_throttle and trimmedPilotControl_long (F16_control.dml with SAS and autopilot
# off: el = -25 longStk, PWR = 100 throttle) solved for u_dot = w_dot = q_dot = 0 by
# uavdyn::trim_daveml (loop/daveml_controller.hpp); the pitch below is only its first guess. The
# Earth's rotation and the transport rate then turn the airplane slowly, as in the tools' runs.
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
  position: {lat_deg: 36.01916667, lon_deg: -75.67444444, h_m: 3051.9624}   # 10013 ft
  velocity: {ned_mps: [121.92, 121.92, 0]}     # (400, 400, 0) ft/s relative to the Earth
  euler_deg: {roll: 0, pitch: 2.64, yaw: 45}   # pitch: the trim's first guess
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
    altitudeMslCommand: 10013
    trueBaseCourseCommand: 45
    lateralDeviationError: 0
    pilotControl_throttle: 0
    pilotControl_long: 0
    pilotControl_lat: 0
    pilotControl_yaw: 0
  trim:                                # the law's own trim (loop/daveml_law_trim.hpp)
    inputs: [trimmedPilotControl_throttle, trimmedPilotControl_long]
    from_trim: {equivalentAirspeedCommand: equivalentAirspeed}         # hold the trim's equivalent airspeed
