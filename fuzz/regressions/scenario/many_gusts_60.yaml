vehicle:                  # the sphere of vehicles/sphere.yaml with CD = 0 (the case's CD_override)
  name: NESC sphere, dragless
  source: NASA/TM-2015-218675, cannonball_inertia.dml and cannonball_aero.dml, CD overridden to 0 (Atmos_01)
  mass_kg: 14.5939029372
  inertia_kgm2: {Ixx: 4.88094461388, Iyy: 4.88094461388, Izz: 4.88094461388}
  reference: {area_m2: 0.01824146545248, span_m: 0.1524, chord_m: 0.1524}
  aerodynamics:
    model: constant
    C_D: 0.0
    damping_min_airspeed_mps: 0.1524
    reference_point_m: [0, 0, 0]
earth:
  model: wgs84
  rotating: true
gravity:
  model: j2
  J2: 1.08262982e-3
atmosphere:
  model: us1976
  temperature_offset_K: 0
initial:
  position: {lat_deg: 0, lon_deg: 0, h_m: 9144}
  velocity: {ned_mps: [0, 0, 0]}
  euler_deg: {roll: 0, pitch: 0, yaw: 0}
  body_rates_dps: {p: 0, q: 0, r: 0, relative_to: inertial}
simulation:
  duration_s: 30
  integrator: dp45
  step_s: 0.1
  rtol: 1.0e-10
  atol: 1.0e-10
  stop: {at_ground: true, min_h_m: 0}
output:
  rate_hz: 10
gust:
  - {start_time_s: 0, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 1, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 2, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 3, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 4, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 5, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 6, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 7, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 8, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 9, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 10, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 11, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 12, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 13, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 14, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 15, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 16, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 17, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 18, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 19, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 20, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 21, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 22, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 23, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 24, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 25, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 26, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 27, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 28, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 29, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 30, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 31, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 32, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 33, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 34, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 35, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 36, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 37, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 38, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 39, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 40, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 41, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 42, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 43, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 44, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 45, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 46, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 47, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 48, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 49, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 50, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 51, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 52, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 53, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 54, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 55, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 56, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 57, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 58, length_m: 30, amplitude_mps: [0, 0, 1]}
  - {start_time_s: 59, length_m: 30, amplitude_mps: [0, 0, 1]}
