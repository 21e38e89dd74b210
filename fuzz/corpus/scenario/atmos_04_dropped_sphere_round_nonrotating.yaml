vehicle:
  name: NESC sphere
  source: NASA/TM-2015-218675, cannonball_inertia.dml and cannonball_aero.dml
  mass_kg: 14.5939029372
  inertia_kgm2: {Ixx: 4.88094461388, Iyy: 4.88094461388, Izz: 4.88094461388}
  reference: {area_m2: 0.01824146545248, span_m: 0.1524, chord_m: 0.1524}
  aerodynamics:
    model: constant
    C_D: 0.1
    damping_min_airspeed_mps: 0.1524
    reference_point_m: [0, 0, 0]
earth:
  model: sphere
  rotating: false
  radius_m: 6371007.3846552
gravity:
  model: point_mass          # GM / r^2; GM = WGS-84's 3.986004418e14 m^3/s^2 (the default)
atmosphere:
  model: us1976
  temperature_offset_K: 0
initial:
  position: {lat_deg: 0, lon_deg: 0, h_m: 9144}
  velocity: {ned_mps: [0, 0, 0]}
  euler_deg: {roll: 0, pitch: 0, yaw: 0}
  body_rates_dps: {p: 10, q: 20, r: 30, relative_to: inertial}
simulation:
  duration_s: 30
  integrator: dp45
  step_s: 0.1
  rtol: 1.0e-10
  atol: 1.0e-10
  stop: {at_ground: true, min_h_m: 0}
output:
  rate_hz: 10
