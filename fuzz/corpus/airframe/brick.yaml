name: NESC brick
source: NASA/TM-2015-218675, brick_inertia.dml and brick_aero.dml
mass_kg: 2.2679618958554433
inertia_kgm2: {Ixx: 0.002568217474028826, Iyy: 0.008421011037432317, Izz: 0.009754655939005819}
reference: {area_m2: 0.0206449135488000, span_m: 0.101598984, chord_m: 0.203201016}
aerodynamics:
  model: constant
  C_D: 0.01
  C_ell_p: -1.0
  C_ell_r: 0.0
  C_m_q: -1.0
  C_n_p: 0.0
  C_n_r: -1.0
  damping_min_airspeed_mps: 0.1524
  reference_point_m: [0, 0, 0]
