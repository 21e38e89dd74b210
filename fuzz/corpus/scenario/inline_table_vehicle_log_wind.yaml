vehicle:
  name: inline table
  mass_kg: 2.0
  inertia_kgm2: {Ixx: 0.1, Iyy: 0.2, Izz: 0.25}
  reference: {area_m2: 0.4, span_m: 2.0, chord_m: 0.2}
  aerodynamics:
    model: table
    C_L:
      - axes:
          - {variable: alpha, breakpoints_deg: [-10, 0, 10]}
          - {variable: elevator, breakpoints_deg: [-20, 20]}
        values: [-0.7, -0.5, 0.1, 0.3, 0.9, 1.1]
    C_m_q: -8
  propulsion:
    - {name: p1, model: simple, S_prop_m2: 0.03, C_prop: 1, k_motor_mps: 20}
    - {name: p2, model: simple, S_prop_m2: 0.03, C_prop: 1, k_motor_mps: 20, position_m: [0, 0.5, 0], thrust_axis: [1, 0, 0], spin: -1}
earth:
  model: sphere
  radius_m: 6371000
  rotating: false
  origin: {lat_deg: -33.9, lon_deg: 151.2, h_m: 20}
gravity:
  model: point_mass
atmosphere:
  model: constant
  density_kgpm3: 1.225
wind:
  steady_ned_mps: [5, 0, 0]
  shear: {model: logarithmic, reference_h_m: 6.096, roughness_length_m: 0.04572}
gust: {start_time_s: 1, length_m: 30, amplitude_mps: [0, 1, 0]}
initial:
  position: {lat_deg: -33.9, lon_deg: 151.2, h_m: 500}
  velocity: {body_mps: [18, 0, 1]}
  euler_deg: {roll: 5, pitch: 2, yaw: 270}
  body_rates_dps: {p: 1, q: 0, r: -1, relative_to: earth}
simulation:
  duration_s: 5
  integrator: rk4
  step_s: 0.01
output:
  rate_hz: 10
