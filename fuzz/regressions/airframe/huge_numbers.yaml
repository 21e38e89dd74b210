name: NESC sphere
source: NASA/TM-2015-218675, cannonball_inertia.dml and cannonball_aero.dml
mass_kg: 1e308
inertia_kgm2: {Ixx: 4.88094461388, Iyy: 4.88094461388, Izz: 4.88094461388}
reference: {area_m2: 0.01824146545248, span_m: 0.1524, chord_m: 0.1524}
aerodynamics:
  model: constant
  C_D: 1.7976931348623157e308
  damping_min_airspeed_mps: 0.1524
  reference_point_m: [0, 0, 0]
