# NESC check-case Atmos_01: dropped dragless sphere.
# Verifies: gravitation, translational equations of motion.
# Source: NASA/TM-2015-218675, "Check-Cases for Verification of 6-Degree-of-Freedom Flight Vehicle
# Simulations" (NESC, Murri, Jackson, Shelton et al., 2015); the case definition compiled in
# ../shared/refdata/nesc_checkcases/scenarios.json (case Atmos_01) and README.md.
# Original definition (US customary units; SI values below use 1 ft = 0.3048 m exactly):
#   vehicle: sphere (cannonball), CD overridden to 0
#   Earth: WGS-84, rotating; gravity: J2; atmosphere: US 1976 (no effect without drag); wind: none
#   initial: lat 0 deg, lon 0 deg, altitude 30000 ft; velocity relative to the Earth 0 ft/s;
#     Euler angles (psi, theta, phi) 0, 0, 0 deg; body rates wrt inertial 0, 0, 0 deg/s
#     (the same as -0.004178073, 0, 0 deg/s wrt the Earth)
#   duration 30 s
#   Reference (README): altitude at 30 s 15598.90 ft, down velocity 960.2931 ft/s.
vehicle:                  # the sphere of vehicles/sphere.yaml with C_D = 0 (the case's CD_override)
  name: NESC sphere, dragless
  source: NASA/TM-2015-218675, cannonball_inertia.dml and cannonball_aero.dml, CD overridden to 0 (Atmos_01)
  mass_kg: 14.5939029372  # 1 slug
  inertia_kgm2: {Ixx: 4.88094461388, Iyy: 4.88094461388, Izz: 4.88094461388}  # 3.6 slug ft^2 each
  reference: {area_m2: 0.01824146545248, span_m: 0.1524, chord_m: 0.1524}      # 0.1963495 ft^2; 0.5 ft
  aerodynamics:
    model: constant
    C_D: 0.0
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
  body_rates_dps: {p: 0, q: 0, r: 0, relative_to: inertial}
simulation:
  duration_s: 30
  integrator: dp45
  step_s: 0.1               # largest DP45 step
  rtol: 1.0e-10
  atol: 1.0e-10
  stop: {at_ground: true, min_h_m: 0}   # not reached: the sphere is still above 4 km at 30 s
output:
  rate_hz: 10
