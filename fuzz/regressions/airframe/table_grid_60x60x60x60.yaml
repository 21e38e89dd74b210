name: big grid
mass_kg: 2.0
inertia_kgm2: {Ixx: 0.1, Iyy: 0.2, Izz: 0.25}
reference: {area_m2: 0.4, span_m: 2.0, chord_m: 0.2}
aerodynamics:
  model: table
  C_L:
    - axes:
        - {variable: alpha, breakpoints_deg: &b [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59]}
        - {variable: beta, breakpoints_deg: *b}
        - {variable: elevator, breakpoints_deg: *b}
        - {variable: aileron, breakpoints_deg: *b}
      values: [0]
