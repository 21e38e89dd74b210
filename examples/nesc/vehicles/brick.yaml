# The NESC check-case brick: a tumbling 8 x 4 x 2 inch brick with rate damping and a small drag.
# Source: NASA/TM-2015-218675 (NESC check-cases, Murri, Jackson, Shelton et al., 2015), DAVE-ML
# models brick_inertia.dml and brick_aero.dml; ../shared/refdata/nesc_checkcases/
# scenarios.json, vehicles.brick. This is the model as the DML files give it (CD = 0.01); the
# check-cases 2 and 3 fly it with CD = 0 (and case 2 without damping): see their scenario files.
# Original US customary values and their SI conversion (1 ft = 0.3048 m, 1 slug = 14.5939029372 kg,
# 1 slug ft^2 = 1.3558179483 kg m^2; computed in double precision):
#   mass    0.155404754 slug     = 2.2679618958554433 kg
#   Ixx     0.00189422 slug ft^2 = 0.002568217474028826 kg m^2
#   Iyy     0.006211019 slug ft^2 = 0.008421011037432317 kg m^2
#   Izz     0.007194665 slug ft^2 = 0.009754655939005819 kg m^2; products of inertia 0
#   S_ref   0.22222 ft^2         = 0.0206449135488000 m^2
#   b_ref   0.33333 ft           = 0.101598984 m
#   c_ref   0.66667 ft           = 0.203201016 m
#   CD 0.01; Clp = Cmq = Cnr = -1 /rad, Clr = Cnp = 0; other coefficients 0
#   damping airspeed floor 0.5 ft/s = 0.1524 m/s (minValue of trueAirspeed in brick_aero.dml)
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
