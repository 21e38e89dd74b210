name: twin
mass_kg: 12
inertia_kgm2: {Ixx: 1.0, Iyy: 1.2, Izz: 2.0}
reference: {area_m2: 0.7, span_m: 3.0, chord_m: 0.24}
aerodynamics:
  model: constant
  C_D: 0.05
  C_Y: 0.0
  C_L: 0.4
  C_ell: 0
  C_m: 0
  C_n: 0
  C_ell_p: -0.4
  C_ell_r: 0.05
  C_m_q: -20
  C_n_p: -0.02
  C_n_r: -0.08
propulsion:
  - name: left
    model: motor_propeller
    position_m: [0.2, -0.8, 0.0]
    thrust_axis: [1.0, 0.0, 0.0]
    spin: -1
    diameter_m: 0.4
    kv_rpm_per_volt: 300
    resistance_ohm: 0.05
    no_load_current_A: 1.0
    cells: 6
    cell_voltage_V: 3.8
    C_T0: 0.09
    C_T1: -0.06
    C_T2: -0.1
    C_Q0: 0.005
    C_Q1: 0.005
    C_Q2: -0.016
    rotor_dynamics: true
    rotor_inertia_kg_m2: 0.001
  - name: right
    model: motor_propeller
    position_m: [0.2, 0.8, 0.0]
    spin: 1
    diameter_m: 0.4
    kv_rpm_per_volt: 300
    resistance_ohm: 0.05
    no_load_current_A: 1.0
    cells: 6
    C_T0: 0.09
    C_T1: -0.06
    C_T2: -0.1
    C_Q0: 0.005
    C_Q1: 0.005
    C_Q2: -0.016
    rotor_dynamics: false
    rotor_inertia_kg_m2: 0.0
controls:
  mixer: conventional
  elevator: {min_deg: -30, max_deg: 30}
  throttle: {min: 0, max: 1, time_constant_s: 0.05}
