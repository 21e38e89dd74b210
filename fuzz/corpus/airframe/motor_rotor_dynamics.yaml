name: twin
mass_kg: 12
inertia_kgm2: {Ixx: 1.0, Iyy: 1.2, Izz: 2.0}
reference: {area_m2: 0.7, span_m: 3.0, chord_m: 0.24}
aerodynamics:
  model: constant
  CD: 0.05
  CY: 0.0
  CL: 0.4
  Cl: 0
  Cm: 0
  Cn: 0
  Clp: -0.4
  Clr: 0.05
  Cmq: -20
  Cnp: -0.02
  Cnr: -0.08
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
