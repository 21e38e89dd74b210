name: vtail
source: a hand-made vehicle for the fuzz corpus
mass_kg: 3.5
inertia_kgm2: {Ixx: 0.3, Iyy: 0.4, Izz: 0.6, Ixz: 0.02}
reference: {area_m2: 0.6, span_m: 2.4, chord_m: 0.25}
aerodynamics:
  model: beard_mclain
  drag_model: linear
  C_L_0: 0.2
  C_L_alpha: 5.0
  C_L_q: 7.0
  C_L_delta_e: 0.1
  C_D_0: 0.03
  C_D_alpha: 0.3
  C_D_q: 0.0
  C_D_delta_e: 0.01
  C_m_0: 0.01
  C_m_alpha: -2.0
  C_m_q: -30.0
  C_m_delta_e: -0.9
  M: 50.0
  alpha0_deg: 27
  C_Y_beta: -0.9
  C_ell_p: -0.5
  C_n_r: -0.1
  damping_min_airspeed_mps: 1.0
  reference_point_m: [0, 0, 0]
controls:
  mixer: vtail
  ruddervator_right: {min_deg: -25, max_deg: 25, rate_limit_dps: 200, time_constant_s: 0.03}
  ruddervator_left: {min_deg: -25, max_deg: 25, time_constant_s: 0.03}
  aileron: {min_deg: -20, max_deg: 20}
  flaps: {min_deg: 0, max_deg: 40, time_constant_s: 0.5}
  throttle: {min: 0.05, max: 0.95, rate_limit_per_s: 2, time_constant_s: 0.1}
