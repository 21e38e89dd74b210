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
# Trim and controller as in atmos_11_f16_trim_subsonic.yaml (SAS and autopilot off).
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
