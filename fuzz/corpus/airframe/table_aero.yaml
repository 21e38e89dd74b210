name: table glider
mass_kg: 2.0
inertia_kgm2: {Ixx: 0.1, Iyy: 0.2, Izz: 0.25, Ixy: 0.0, Iyz: 0.0, Ixz: 0.01}
reference: {area_m2: 0.4, span_m: 2.0, chord_m: 0.2}
aerodynamics:
  model: table
  force_axes: stability
  C_D:
    - axes:
        - {variable: alpha, breakpoints_deg: [-10, 0, 10, 20]}
      values: [0.05, 0.02, 0.05, 0.2]
  C_Y:
    - axes:
        - {variable: beta, breakpoints_rad: [-0.3, 0.3]}
        - {variable: rudder, breakpoints_deg: [-20, 20]}
      values: [0.3, 0.25, -0.25, -0.3]
  C_L:
    - axes:
        - {variable: alpha, breakpoints_deg: [-10, 0, 10]}
      values: [-0.6, 0.2, 1.0]
    - axes:
        - {variable: elevator, breakpoints_rad: [-0.5, 0.5]}
        - {variable: mach, breakpoints: [0.0, 0.5]}
      values: [-0.1, -0.2, 0.1, 0.2]
  C_ell:
    - axes:
        - {variable: aileron, breakpoints_deg: [-20, 20]}
        - {variable: beta, breakpoints_deg: [-10, 10]}
        - {variable: flaps, breakpoints_deg: [0, 30]}
      values: [0.1, 0.1, 0.12, 0.12, -0.1, -0.1, -0.12, -0.12]
  C_m:
    - axes:
        - {variable: alpha, breakpoints_deg: [-10, 10]}
        - {variable: elevator, breakpoints_deg: [-20, 20]}
        - {variable: mach, breakpoints: [0, 0.3]}
        - {variable: flaps, breakpoints_deg: [0, 30]}
      values: [0.2, 0.2, 0.2, 0.2, -0.2, -0.2, -0.2, -0.2, 0.1, 0.1, 0.1, 0.1, -0.3, -0.3, -0.3, -0.3]
  C_n:
    - axes:
        - {variable: beta, breakpoints_deg: [-10, 10]}
      values: [-0.02, 0.02]
  C_D_q: 0.0
  C_Y_p: 0.0
  C_Y_r: 0.1
  C_L_q: 4.0
  C_ell_p: -0.5
  C_ell_r: 0.1
  C_m_q: -10.0
  C_n_p: -0.05
  C_n_r: -0.1
  damping_min_airspeed_mps: 0.5
  reference_point_m: [0.01, 0, 0]
propulsion:
  - name: motor
    model: simple
    S_prop_m2: 0.03
    C_prop: 1.0
    k_motor_mps: 20
    k_T_P_N_m_s2: 0.0
    k_Omega_radps: 0.0
