#include "uavdyn/guidance/path_follower.hpp"

#include <cmath>

namespace uavdyn {

double unwrap_toward(double a, double ref) {
  // a + 2 pi k with k the nearest integer to (ref - a) / (2 pi): within pi of ref. Below half a
  // turn k is the zero of the turns' sign that std::round returns, without the call.
  const double turns = (ref - a) / (2.0 * kPi);
  const double k = std::abs(turns) < 0.5 ? std::copysign(0.0, turns) : std::round(turns);
  return a + 2.0 * kPi * k;
}

StraightLine make_straight_line(const Vec3& r_N, const Vec3& q_N) {
  StraightLine line;
  line.r_N = r_N;
  line.q_N = q_N;
  line.course = std::atan2(q_N.y(), q_N.x());
  line.sin_course = std::sin(line.course);
  line.cos_course = std::cos(line.course);
  line.q_h = std::hypot(q_N.x(), q_N.y());
  line.n_N = Vec3(q_N.y() / line.q_h, -q_N.x() / line.q_h, 0.0);
  return line;
}

FollowerCommand follow_line(const StraightLine& line, const Vec3& p_N, double chi, const PathGains& gains) {
  FollowerCommand out;
  const double chi_q = unwrap_toward(line.course, chi);
  // unwrap_toward adds 2 pi k: with k = 0 (the common case) chi_q is the line's course itself.
  const bool own = chi_q == line.course;
  const double sin_q = own ? line.sin_course : std::sin(chi_q);
  const double cos_q = own ? line.cos_course : std::cos(chi_q);
  const Vec3 e_N = p_N - line.r_N;
  const double e_py = -sin_q * e_N.x() + cos_q * e_N.y();
  out.course = chi_q - gains.chi_inf * (2.0 / kPi) * std::atan(gains.k_path * e_py);
  out.cross_track = e_py;
  // s: e projected on the vertical plane that holds the line (remove the component along
  // n = q x k / |q x k|, k = down unit vector); its horizontal length is the distance along the line.
  const Vec3& n_N = line.n_N;
  const Vec3 s_N = e_N - e_N.dot(n_N) * n_N;
  out.down = line.r_N.z() + std::sqrt(s_N.x() * s_N.x() + s_N.y() * s_N.y()) * line.q_N.z() / line.q_h;
  out.roll_ff = 0.0;
  return out;
}

FollowerCommand follow_line(const Vec3& r_N, const Vec3& q_N, const Vec3& p_N, double chi, const PathGains& gains) {
  return follow_line(make_straight_line(r_N, q_N), p_N, chi, gains);
}

FollowerCommand follow_orbit(const Vec3& c_N, double rho, int lambda, const Vec3& p_N, double chi, double groundspeed,
                             double g, const PathGains& gains) {
  FollowerCommand out;
  const double dn = p_N.x() - c_N.x(), de = p_N.y() - c_N.y();
  const double d = std::hypot(dn, de);
  const double gamma = unwrap_toward(std::atan2(de, dn), chi);
  const double lam = static_cast<double>(lambda);
  out.course = gamma + lam * (0.5 * kPi + std::atan(gains.k_orbit * (d - rho) / rho));
  out.down = c_N.z();
  out.roll_ff = lam * std::atan(groundspeed * groundspeed / (g * rho));
  out.cross_track = d - rho;
  return out;
}

}  // namespace uavdyn
