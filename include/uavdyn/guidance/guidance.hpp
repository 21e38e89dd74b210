#pragma once
/// @file
/// Guidance along waypoints (Beard & McLain, chapters 10 and 11): the path manager turns a list
/// of waypoints into straight lines and orbits (half-plane switching; fillets of a given radius,
/// or Dubins paths of the minimum turn radius, between legs; loiter on an orbit at the last
/// waypoint), and the vector-field path follower turns the active segment into the course,
/// height and airspeed commands of the autopilot. Course, not heading, is followed; the wind is
/// used only when the mission says it is known. Equations: docs/models.md, "Guidance".
///
/// update() does not allocate, look up strings or do I/O.

#include <string>
#include <vector>

#include "uavdyn/guidance/dubins.hpp"
#include "uavdyn/guidance/mission_params.hpp"
#include "uavdyn/guidance/path_follower.hpp"
#include "uavdyn/math/types.hpp"

namespace uavdyn {

/// Where the aircraft is (true state or sensors): position from the origin No in NED (m), course
/// and ground speed, airspeed, and the wind (NED, m/s; used only when the mission knows it).
struct GuidanceInput {
  double t = 0.0;
  Vec3 p_N = Vec3::Zero();
  double chi = 0.0;          ///< course (rad)
  double groundspeed = 0.0;  ///< (m/s)
  double airspeed = 0.0;     ///< (m/s)
  Vec3 wind_N = Vec3::Zero();
};

/// The commands and the path-following errors of one update.
struct GuidanceOutput {
  double course = 0.0;       ///< chi_c (rad)
  double height = 0.0;       ///< h_c (m above the ellipsoid): the height of No minus the commanded down
  double airspeed = 0.0;     ///< Va_c (m/s)
  double roll_ff = 0.0;      ///< roll feed-forward on an orbit (rad): atan(Vg^2 / (g R)) with its direction
  double cross_track = 0.0;  ///< signed lateral distance from the path (m): e_py on a line, d - rho on an orbit
  double altitude_error = 0.0;  ///< h - h_c (m), h = height of No - p_N.z()
  int leg = 0;               ///< index of the active leg (from waypoint leg to leg + 1); the last leg + 1 while loitering
  int segment = 0;           ///< 0 line, 1 orbit
};

/// The guidance of one aircraft; one per run.
///
/// With waypoints: the path manager's state is the active leg (from waypoint `leg` to
/// `leg + 1`) and its phase (fillet: 0 line, 1 arc; Dubins: 0, 1 start circle, 2 line, 3, 4 end
/// circle); each update checks the phase's half-plane (horizontal components of p - z against
/// the normal; at most one switch per update), then follows the active line or orbit. After the
/// last waypoint it loiters on the orbit of MissionParams::loiter centred on it (leg = number of
/// legs, segment 1). With a command schedule: the scheduled commands, the course unwrapped toward
/// the measured one, cross_track 0, leg 0 and segment 2.
///
/// Airspeed: the leg's (MissionParams::leg_airspeed). Heights: h_c = origin_height - down_c.
/// Fillet arcs hold the height of their waypoint; Dubins legs hold the height of the leg's end
/// waypoint. Orbit feed-forward speed: the measured ground speed if wind_known, else the measured
/// airspeed (no-wind assumption Vg = Va).
///
/// Storage: the validated params (the waypoint list copied once, at construction) and a fixed
/// set of scalars and Vec3s; nothing is allocated after construction.
class Guidance {
 public:
  /// Validates `params` (ConfigError as MissionParams::validate); geodetic waypoints must have
  /// been resolved (resolve_waypoints) first: "mission.waypoints[i]: given geodetically and not
  /// resolved ...". Starts at the first leg (call reset to restart).
  explicit Guidance(const MissionParams& params);

  /// Restarts at the first leg, from where the aircraft is.
  void reset(const GuidanceInput& in);
  /// One update: the path manager's switch, then the follower's commands and errors.
  void update(const GuidanceInput& in, GuidanceOutput& out);

  /// Log columns (the commands "chi_c_deg", "h_c_m"... are the autopilot's; these are "cross_track_m",
  /// "altitude_error_m", "leg", "segment", "phase" (the manager's phase in the leg, -)).
  int output_count() const;
  std::vector<std::string> output_names() const;
  void calc_outputs(double* out) const;

  const MissionParams& params() const { return params_; }

 private:
  /// The segment being followed.
  struct Segment {
    bool orbit = false;
    StraightLine line;        ///< line: a point, the unit direction and their constants
    Vec3 c_N = Vec3::Zero();                       ///< orbit: centre (its down is the commanded down)
    double rho = 1.0;
    int lambda = 1;
  };

  /// What the path manager checks on the active leg (straight and fillet transitions), computed
  /// from the waypoints once per leg (set_leg_switching) with the formulas that manage() used to
  /// evaluate on every update.
  struct LegSwitching {
    Vec3 q = Vec3::UnitX();       ///< unit horizontal direction of the leg
    Vec3 n = Vec3::UnitX();       ///< straight: the normal of the switching half-plane at the end waypoint
    bool at_waypoint = true;      ///< fillet: no arc (the last leg, or straight on): switch at the end waypoint
    Vec3 q_next = Vec3::UnitX();  ///< fillet: unit horizontal direction of the next leg
    Vec3 z1 = Vec3::Zero();       ///< fillet: where the arc starts (half-plane normal q)
    Vec3 z2 = Vec3::Zero();       ///< fillet: where the arc ends (half-plane normal q_next)
    Vec3 c_N = Vec3::Zero();      ///< fillet: the arc's centre
    int lambda = 1;               ///< fillet: the arc's direction (+1 clockwise)
  };
  /// Direction of leg i, unit (3D) and unit horizontal.
  Vec3 leg_q(int i) const;
  Vec3 leg_qh(int i) const;
  /// The course at waypoint i for Dubins paths.
  double waypoint_course(int i) const;
  /// Enters leg i (phase 0); the loiter when i is the number of legs.
  void enter_leg(int i);
  /// Checks the active phase's half-plane and advances the leg or phase; sets segment_.
  void manage(const Vec3& p_N);
  /// Sets switching_ for the active leg (leg_ < legs_).
  void set_leg_switching();
  void set_line(const Vec3& r_N, const Vec3& q_N);
  void set_orbit(const Vec3& c_N, double rho, int lambda);

  MissionParams params_;
  int legs_ = 0;              ///< number of legs (waypoints - 1)
  double turn_radius_ = 0.0;  ///< (m)
  int leg_ = 0;
  int phase_ = 0;
  Segment segment_;
  LegSwitching switching_;
  DubinsPath dubins_;         ///< of the active leg (dubins transition)
  GuidanceOutput last_;       ///< for calc_outputs
};

}  // namespace uavdyn
