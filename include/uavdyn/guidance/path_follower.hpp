#pragma once
/// @file
/// Vector-field path following (Beard & McLain, chapter 10): the course and down commands that
/// bring the aircraft onto a straight line or an orbit and hold it there. Pure functions, no
/// allocation. Frames: positions from No in N (m), courses from north, clockwise (rad).

#include "uavdyn/guidance/mission_params.hpp"
#include "uavdyn/math/types.hpp"

namespace uavdyn {

/// What a path follower commands.
struct FollowerCommand {
  double course = 0.0;       ///< chi_c (rad), within pi of the current course
  double down = 0.0;         ///< commanded down position (m, in N); height = origin height - down
  double roll_ff = 0.0;      ///< roll feed-forward (rad); 0 on a line
  double cross_track = 0.0;  ///< e_py on a line (m, > 0 right of the line), d - rho on an orbit (m, > 0 outside)
};

/// The angle a + 2 pi k closest to `ref` (rad): a unwrapped toward ref, in [ref - pi, ref + pi].
double unwrap_toward(double a, double ref);

/// A straight line through r_N with the unit direction q_N (NED), with what follow_line needs of
/// it that does not change along the line, computed once (make_straight_line): the line's course
/// atan2(q_e, q_n), its sine and cosine, the horizontal length of q and the horizontal unit normal
/// n = (q_e, -q_n, 0) / that length.
struct StraightLine {
  Vec3 r_N = Vec3::Zero();        ///< a point of the line (m, N)
  Vec3 q_N = Vec3::UnitX();       ///< unit direction (N)
  double course = 0.0;            ///< atan2(q_e, q_n) (rad), in [-pi, pi]
  double sin_course = 0.0;        ///< sin(course)
  double cos_course = 1.0;        ///< cos(course)
  double q_h = 1.0;               ///< hypot(q_n, q_e) (-)
  Vec3 n_N = Vec3(0.0, -1.0, 0.0);  ///< (q_e / q_h, -q_n / q_h, 0)
};

/// The line through r_N with direction q_N (unit, not vertical) and its constants.
StraightLine make_straight_line(const Vec3& r_N, const Vec3& q_N);

/// follow_line on a line made once: the same result, bit for bit, as follow_line(line.r_N,
/// line.q_N, ...), without the line's trigonometry on each call (the sine and cosine of the
/// course are the line's own whenever the unwrapped course is the line's course itself, else
/// they are computed). The horizontal length of s is sqrt(s_n^2 + s_e^2) (within an ulp of hypot:
/// s is at most the distance to the line's point, no overflow).
FollowerCommand follow_line(const StraightLine& line, const Vec3& p_N, double chi, const PathGains& gains);

/// Straight line through r_N with direction q_N (unit, NED):
/// chi_q = atan2(q_e, q_n) unwrapped toward chi; e_py = -sin(chi_q)(p_n - r_n) + cos(chi_q)(p_e - r_e);
/// chi_c = chi_q - chi_inf (2/pi) atan(k_path e_py);
/// down_c = r_d + sqrt(s_n^2 + s_e^2) q_d / sqrt(q_n^2 + q_e^2), with s the projection of p - r on the
/// vertical plane of the line (B&M eq. 10.5 and algorithm 3; the book writes h_c = -down_c).
/// @param p_N aircraft position (m, N); @param chi its course (rad). q_N must not be vertical.
FollowerCommand follow_line(const Vec3& r_N, const Vec3& q_N, const Vec3& p_N, double chi, const PathGains& gains);

/// Orbit of centre c_N, radius rho (m), direction lambda (+1 clockwise seen from above):
/// d = |p - c| horizontally, gamma = atan2(p_e - c_e, p_n - c_n) unwrapped toward chi;
/// chi_c = gamma + lambda (pi/2 + atan(k_orbit (d - rho) / rho)); down_c = c_d;
/// roll_ff = lambda atan(Vg^2 / (g rho)) (B&M eq. 10.13, algorithm 4; the feed-forward of mavsim).
/// @param groundspeed the speed used in the feed-forward (m/s); @param g gravity (m/s^2)
FollowerCommand follow_orbit(const Vec3& c_N, double rho, int lambda, const Vec3& p_N, double chi, double groundspeed,
                             double g, const PathGains& gains);

}  // namespace uavdyn
