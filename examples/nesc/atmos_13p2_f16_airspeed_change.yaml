# NESC check-case Atmos_13p2: F-16 airspeed change.
# Source: NASA/TM-2015-218675 (NESC check-cases, Murri, Jackson, Shelton et al., 2015); the case
# definition compiled in ../shared/refdata/nesc_checkcases/scenarios.json (case Atmos_13p2).
# Original definition: the trimmed flight of Atmos_11 (atmos_11_f16_trim_subsonic.yaml) flown with
# F16_control.dml's stability augmentation and autopilot on; at t = 5 s the airspeed command steps -5 KEAS; duration 20 s
# (sims 02, 04; sim 05 ran longer).
# Controller and trim: the controller section at the end of this file.
# The trim is made with the law as flown (SAS and autopilot on), solving its trim variables
# trimmedPilotControl_throttle and _long: the law's LQR acts on deviations from the file's constant
# trimmedTheta = trimmedAlpha = 2.6538 deg and trimmedKEAS, which the trim variables then absorb, so
# that the flight starts steady, as the tools' does (their pitch stays 2.6387..2.6433 deg until the
# command).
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
  duration_s: 20
  integrator: rk4
  step_s: 0.01
  stop: {at_ground: true, min_h_m: 0}
output:
  rate_hz: 1
controller:                            # the F-16's control law in the loop (docs/scenario_format.md, "A DAVE-ML controller")
  model: daveml
  file: vehicles/F16_S119/F16_control.dml   # sampled at every RK4 step (100 Hz), held over the step
  set:                                 # the law's inputs (file units: kt, ft, deg)
    stabilityAugmentationOn_disc: 1
    autopilotOn_disc: 1
    equivalentAirspeedCommand: 287.8088596   # the file's trimmedKEAS; replaced by the trim's (from_trim)
    altitudeMslCommand: 10013
    trueBaseCourseCommand: 45
    lateralDeviationError: 0
    pilotControl_throttle: 0
    pilotControl_long: 0
    pilotControl_lat: 0
    pilotControl_yaw: 0
  commands:
    - {t_s: 5, input: equivalentAirspeedCommand, change: -5}   # -5 kt from the trim's
  trim:                                # the law's own trim (loop/daveml_law_trim.hpp)
    inputs: [trimmedPilotControl_throttle, trimmedPilotControl_long]
    first_set: {stabilityAugmentationOn_disc: 0, autopilotOn_disc: 0}   # the documentation's trim first
    from_trim: {equivalentAirspeedCommand: equivalentAirspeed}         # hold the trim's equivalent airspeed
