name: Aerosonde (mavsim)
source: randybeard/mavsim_public mavsim_python/parameters/aerosonde_parameters.py (commit a514cf1); Beard & McLain, Small Unmanned Aircraft (2012) and McLain's propeller addendum; limits and actuator lags are choices, not from the source
mass_kg: 11.0
inertia_kgm2: {Ixx: 0.8244, Iyy: 1.135, Izz: 1.759, Ixz: 0.1204}
reference: {area_m2: 0.55, span_m: 2.8956, chord_m: 0.18994}
aerodynamics:
  model: beard_mclain
  drag_model: quadratic_polar
  C_L_0: 0.23
  C_L_alpha: 5.61
  C_L_q: 7.95
  C_L_delta_e: 0.13
  C_D_p: 0.0
  C_D_q: 0.0
  C_D_delta_e: 0.0135
  C_m_0: 0.0135
  C_m_alpha: -2.74
  C_m_q: -38.21
  C_m_delta_e: -0.99
  M: 50.0
  alpha0_rad: 0.47
  e_oswald: 0.9
  C_Y_0: 0.0
  C_Y_beta: -0.98
  C_Y_p: 0.0
  C_Y_r: 0.0
  C_Y_delta_a: 0.075
  C_Y_delta_r: 0.19
  C_ell_0: 0.0
  C_ell_beta: -0.13
  C_ell_p: -0.51
  C_ell_r: 0.25
  C_ell_delta_a: 0.17
  C_ell_delta_r: 0.0024
  C_n_0: 0.0
  C_n_beta: 0.073
  C_n_p: 0.069
  C_n_r: -0.095
  C_n_delta_a: -0.011
  C_n_delta_r: -0.069
propulsion:
  - name: prop
    model: motor_propeller
    position_m: [0.0, 0.0, 0.0]
    thrust_axis: [1.0, 0.0, 0.0]
    spin: 1
    diameter_m: 0.508
    kv_rpm_per_volt: 145.0
    resistance_ohm: 0.042
    no_load_current_A: 1.5
    cells: 12
    cell_voltage_V: 3.7
    C_T0: 0.09357
    C_T1: -0.06044
    C_T2: -0.1079
    C_Q0: 0.00523
    C_Q1: 0.00497
    C_Q2: -0.01664
controls:
  mixer: conventional
  elevator: {min_deg: -30, max_deg: 30, rate_limit_dps: 300, time_constant_s: 0.02}
  aileron: {min_deg: -30, max_deg: 30, rate_limit_dps: 300, time_constant_s: 0.02}
  rudder: {min_deg: -30, max_deg: 30, rate_limit_dps: 300, time_constant_s: 0.02}
  throttle: {min: 0.0, max: 1.0}
