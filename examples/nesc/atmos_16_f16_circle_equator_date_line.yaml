# NESC check-case Atmos_16: the F-16 circling the equator/date-line intersection.
# Verifies: propagation and the geodetic transforms through the sign changes of latitude and longitude.
# Source: NASA/TM-2015-218675 (NESC check-cases, Murri, Jackson, Shelton et al., 2015); the case
# definition compiled in ../shared/refdata/nesc_checkcases/scenarios.json (case Atmos_16).
# Original definition (US customary units; SI values below use 1 ft = 0.3048 m exactly):
#   vehicle: F-16 with the circumnavigating autopilot (F16_gnc.dml), SAS and autopilot on
#   Earth: WGS-84, rotating; gravity: J2; atmosphere: US 1976; wind: none
#   initial: lat 0 deg, lon -179.95 deg, altitude 10000 ft, heading 0 deg, velocity (563.64, 0, 0) ft/s NED
#   duration 180 s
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
  position: {lat_deg: 0, lon_deg: -179.95, h_m: 3048}   # 10000 ft
  velocity: {ned_mps: [171.797472, 0, 0]}   # (563.64, 0, 0) ft/s relative to the Earth
  euler_deg: {roll: 0, pitch: 2.64, yaw: 0}   # pitch: the trim's first guess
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
  file: vehicles/F16_S119/F16_gnc.dml   # sampled at every RK4 step (100 Hz), held over the step
  set:                                 # the law's inputs (file units: kt, ft, deg)
    stabilityAugmentationOn_disc: 1
    autopilotOn_disc: 1
    selectCircumnavigator_disc: 0          # the circle at the equator and the date line
    equivalentAirspeedCommand: 287.8088596   # the file's trimmedKEAS; replaced by the trim's (from_trim)
    altitudeMslCommand: 10000
    pilotControl_throttle: 0
    pilotControl_long: 0
    pilotControl_lat: 0
    pilotControl_yaw: 0
  trim:                                # the law's own trim (loop/daveml_law_trim.hpp)
    inputs: [trimmedPilotControl_throttle, trimmedPilotControl_long]
    first_set: {stabilityAugmentationOn_disc: 0, autopilotOn_disc: 0}   # the documentation's trim first
    from_trim: {equivalentAirspeedCommand: equivalentAirspeed}         # hold the trim's equivalent airspeed
