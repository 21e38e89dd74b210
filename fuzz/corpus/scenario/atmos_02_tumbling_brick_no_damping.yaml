vehicle:
  name: NESC brick, dragless and undamped
  source: NASA/TM-2015-218675, brick_inertia.dml and brick_aero.dml, CD and damping derivatives overridden to 0 (Atmos_02)
  mass_kg: 2.2679618958554433
  inertia_kgm2: {Ixx: 0.002568217474028826, Iyy: 0.008421011037432317, Izz: 0.009754655939005819}
  reference: {area_m2: 0.0206449135488000, span_m: 0.101598984, chord_m: 0.203201016}
  aerodynamics:
    model: constant
    C_D: 0.0
    C_ell_p: 0.0
    C_ell_r: 0.0
    C_m_q: 0.0
    C_n_p: 0.0
    C_n_r: 0.0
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
