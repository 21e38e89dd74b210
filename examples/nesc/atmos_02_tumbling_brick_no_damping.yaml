# NESC check-case Atmos_02: tumbling brick, no damping, no drag.
# Verifies: rotational equations of motion (torque-free Euler equations).
# Source: NASA/TM-2015-218675, "Check-Cases for Verification of 6-Degree-of-Freedom Flight Vehicle
# Simulations" (NESC, Murri, Jackson, Shelton et al., 2015); the case definition compiled in
# ../shared/refdata/nesc_checkcases/scenarios.json (case Atmos_02) and README.md.
# Original definition (US customary units; SI values below use 1 ft = 0.3048 m exactly):
#   vehicle: brick, CD overridden to 0 and all damping derivatives 0
#   Earth: WGS-84, rotating; gravity: J2; atmosphere: US 1976; wind: none
#   initial: lat 0 deg, lon 0 deg, altitude 30000 ft; velocity relative to the Earth 0 ft/s;
#     Euler angles (psi, theta, phi) 0, 0, 0 deg; body rates wrt inertial 10, 20, 30 deg/s
#   duration 30 s
#   Reference (README): body rates at 30 s p, q, r = 12.619, -17.397, 31.120 deg/s.
vehicle:                  # the brick of vehicles/brick.yaml with C_D = 0 and all damping derivatives 0
                          # (the case's CD_override and damping_override): no aerodynamic force or moment
  name: NESC brick, dragless and undamped
  source: NASA/TM-2015-218675, brick_inertia.dml and brick_aero.dml, CD and damping derivatives overridden to 0 (Atmos_02)
  mass_kg: 2.2679618958554433  # 0.155404754 slug
  # 0.00189422, 0.006211019, 0.007194665 slug ft^2
  inertia_kgm2: {Ixx: 0.002568217474028826, Iyy: 0.008421011037432317, Izz: 0.009754655939005819}
  reference: {area_m2: 0.0206449135488000, span_m: 0.101598984, chord_m: 0.203201016}  # 0.22222 ft^2, 0.33333 ft, 0.66667 ft
  aerodynamics:
    model: constant
    C_D: 0.0
    C_ell_p: 0.0
    C_ell_r: 0.0
    C_m_q: 0.0
    C_n_p: 0.0
    C_n_r: 0.0
    damping_min_airspeed_mps: 0.1524   # 0.5 ft/s
    reference_point_m: [0, 0, 0]
earth:
  model: wgs84
  rotating: true            # omega = 7.292115e-5 rad/s
  # origin: defaults to the initial position (0 deg, 0 deg, h)
gravity:
  model: j2
  J2: 1.08262982e-3         # the NESC value (scenarios.json constants.J2_as_used_by_simupy_flight)
  # GM_m3ps2 and radius_m: WGS-84's 3.986004418e14 m^3/s^2 and 6378137 m (the defaults). simupy-flight
  # uses GM = 1.407644311e16 ft^3/s^2 = 3.98600480106885e14 m^3/s^2, 1e-7 larger (about 0.001 ft
  # of altitude after 30 s).
atmosphere:
  model: us1976
  temperature_offset_K: 0
initial:
  position: {lat_deg: 0, lon_deg: 0, h_m: 9144}      # altitude 30000 ft
  velocity: {ned_mps: [0, 0, 0]}        # [0, 0, 0] ft/s relative to the Earth, NED
  euler_deg: {roll: 0, pitch: 0, yaw: 0}
  body_rates_dps: {p: 10, q: 20, r: 30, relative_to: inertial}
simulation:
  duration_s: 30
  integrator: dp45
  step_s: 0.1               # largest DP45 step
  rtol: 1.0e-10
  atol: 1.0e-10
  stop: {at_ground: true, min_h_m: 0}   # not reached: the sphere is still above 4 km at 30 s
output:
  rate_hz: 10
