name: Zagi flying wing (Beard & McLain 2012)
source: Beard & McLain, Small Unmanned Aircraft - Theory and Practice (2012), Appendix E, Tables E.3-E.4, via public transcriptions (C_n_beta sign unconfirmed); limits and actuator lags are choices, not from the source
mass_kg: 1.56
inertia_kgm2: {Ixx: 0.1147, Iyy: 0.0576, Izz: 0.1712, Ixz: 0.0015}
reference: {area_m2: 0.2589, span_m: 1.4224, chord_m: 0.3302}
aerodynamics:
  model: beard_mclain
  drag_model: quadratic_polar
  C_L_0: 0.09167
  C_L_alpha: 3.5016
  C_L_q: 2.8932
  C_L_delta_e: 0.2724
  C_D_p: 0.0254
  C_D_q: 0.0
  C_D_delta_e: 0.3045
  C_m_0: -0.02338
  C_m_alpha: -0.5675
  C_m_q: -1.3990
  C_m_delta_e: -0.3254
  M: 50.0
  alpha0_rad: 0.4712
  e_oswald: 0.9
  C_Y_0: 0.0
  C_Y_beta: -0.07359
  C_Y_p: 0.0
  C_Y_r: 0.0
  C_Y_delta_a: 0.0
  C_ell_0: 0.0
  C_ell_beta: -0.02854
  C_ell_p: -0.3209
  C_ell_r: 0.03066
  C_ell_delta_a: 0.1682
  C_n_0: 0.0
  C_n_beta: -0.00040
  C_n_p: -0.01297
  C_n_r: -0.00434
  C_n_delta_a: -0.00328
propulsion:
  - name: prop
    model: simple
    position_m: [0.0, 0.0, 0.0]
    thrust_axis: [1.0, 0.0, 0.0]
    spin: 1
    S_prop_m2: 0.0314
    C_prop: 1.0
    k_motor_mps: 20.0
    k_T_P_N_m_s2: 0.0
    k_Omega_radps: 0.0
controls:
  mixer: elevon
  elevon_right: {min_deg: -30, max_deg: 30, rate_limit_dps: 300, time_constant_s: 0.02}
  elevon_left: {min_deg: -30, max_deg: 30, rate_limit_dps: 300, time_constant_s: 0.02}
  throttle: {min: 0.0, max: 1.0}
