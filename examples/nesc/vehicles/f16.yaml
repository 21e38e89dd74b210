# The NESC check-case F-16 (NASA/TM-2015-218675, cases 11 to 16), flown from its DAVE-ML
# (ANSI/AIAA S-119) package: the Stevens & Lewis F-16 ("Aircraft Control and Simulation", 2nd ed.,
# 2003) as F16_aero.dml (body-axis coefficients CX, CY, CZ, Cl, Cm, Cn), F16_prop.dml (thrust along
# x_B from the power lever, height and Mach) and F16_inertia.dml (mass, inertia, CG), unmodified
# copies in F16_S119/ beside this file (see its README). Its control laws, F16_control.dml and
# F16_gnc.dml, are the scenarios' controller (loop/daveml_controller.hpp), not part of the airframe.
#   mass 637.1595 slug (20,500 lbf); Ixx, Iyy, Izz = 9496, 55814, 63100 slug ft^2; Ixz = 982 slug ft^2
#   S = 300 ft^2, b = 30 ft, c = 11.32 ft
# CG: 25 % MAC, not the file's default 35 % (the moment reference centre). The check-case tools fly
# it there: F16_control.dml's own trim (alpha = theta = 2.6538 deg, longStk 0.12964, i.e.
# el = -3.241 deg, at 10013 ft and 565.7 ft/s) has Cm = +0.0243 about the 35 % MRC, which the lift
# (CZ = -0.2431) balances about a CG 0.0999 MAC ahead of it; and the tools' trimmed pitch
# (2.639-2.643 deg) is reproduced only there (tests/reference/test_nesc_f16.cpp).
# The inputs and outputs are matched by their S-119 standard names (docs/scenario_format.md,
# "DAVE-ML force components"): the deflections (deg in the files) are uavdyn's elevator, aileron
# and rudder with the files' signs, the power lever (0..100 pct; 50 = MIL, 100 = max afterburner)
# is the throttle 0..1.
# Deflection limits: +-25 deg elevator, +-21.5 deg aileron, +-30 deg rudder, the full throw of
# the control laws (F16_control.dml: el = -25 longStk, ail = -21.5 latStk, rdr = -30 pedal); the
# check-cases model no actuator dynamics, so none here.
name: NESC F-16
source: NASA/TM-2015-218675, F16_aero.dml, F16_prop.dml, F16_inertia.dml (Stevens & Lewis F-16)
mass_daveml:
  file: F16_S119/F16_inertia.dml
  set: {CG_PCT_MAC: 25}   # CG at 25 % MAC, 1.132 ft ahead of the moment reference centre (35 %)
reference: {area_m2: 27.870912, span_m: 9.144, chord_m: 3.450336}  # 300 ft^2, 30 ft, 11.32 ft
aerodynamics:
  model: daveml
  file: F16_S119/F16_aero.dml
propulsion:
  - {name: engine, model: daveml, file: F16_S119/F16_prop.dml}
controls:
  mixer: conventional
  elevator: {min_deg: -25, max_deg: 25}
  aileron: {min_deg: -21.5, max_deg: 21.5}
  rudder: {min_deg: -30, max_deg: 30}
  throttle: {min: 0, max: 1}
