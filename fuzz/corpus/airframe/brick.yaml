name: NESC brick
source: NASA/TM-2015-218675, brick_inertia.dml and brick_aero.dml
mass_kg: 2.2679618958554433
inertia_kgm2: {Ixx: 0.002568217474028826, Iyy: 0.008421011037432317, Izz: 0.009754655939005819}
reference: {area_m2: 0.0206449135488000, span_m: 0.101598984, chord_m: 0.203201016}
aerodynamics:
  model: constant
  CD: 0.01
  Clp: -1.0
  Clr: 0.0
  Cmq: -1.0
  Cnp: 0.0
  Cnr: -1.0
  damping_min_airspeed_mps: 0.1524
  reference_point_m: [0, 0, 0]
