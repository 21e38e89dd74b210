# The NESC check-case sphere ("cannonball"): a 1-slug, 6-inch-diameter ball with constant drag.
# Source: NASA/TM-2015-218675 (NESC check-cases, Murri, Jackson, Shelton et al., 2015), DAVE-ML
# models cannonball_inertia.dml and cannonball_aero.dml (rev. E); ../shared/refdata/
# nesc_checkcases/scenarios.json, vehicles.sphere.
# Original US customary values and their SI conversion (1 ft = 0.3048 m, 1 slug = 14.5939029372 kg,
# 1 slug ft^2 = 1.3558179483 kg m^2; computed in double precision):
#   mass           1 slug               = 14.5939029372 kg
#   Ixx = Iyy = Izz 3.6 slug ft^2       = 4.88094461388 kg m^2; products of inertia 0
#   S_ref          0.1963495 ft^2       = 0.01824146545248 m^2
#   diameter       0.5 ft (6 in)        = 0.1524 m   (the DML gives no span or chord: the sphere has
#                                          no moment coefficients, so they are never used; the
#                                          diameter stands in for both)
#   CD 0.1, all other coefficients 0, no damping derivatives; CG at the moment reference point.
#   damping airspeed floor 0.5 ft/s     = 0.1524 m/s (the DAVE-ML models' minimum, unused here)
name: NESC sphere
source: NASA/TM-2015-218675, cannonball_inertia.dml and cannonball_aero.dml
mass_kg: 14.5939029372
inertia_kgm2: {Ixx: 4.88094461388, Iyy: 4.88094461388, Izz: 4.88094461388}
reference: {area_m2: 0.01824146545248, span_m: 0.1524, chord_m: 0.1524}
aerodynamics:
  model: constant
  C_D: 0.1
  damping_min_airspeed_mps: 0.1524
  reference_point_m: [0, 0, 0]
