// follow_line on a StraightLine made once (guidance/path_follower.hpp) against the line's formulas
// evaluated from r_N and q_N on every call, as follow_line did before the line's constants were
// kept (B&M eq. 10.5 and algorithm 3; the length of s as sqrt(s_n^2 + s_e^2), which replaced
// hypot there): the same doubles, bit for bit, on lines in every
// direction, climbing and descending, and with courses several turns away (where the course is
// unwrapped by 2 pi k and its sine and cosine are computed, not the line's own).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "uavdyn/guidance/path_follower.hpp"

namespace uavdyn {
namespace {

PathGains gains() {
  PathGains g;
  g.chi_inf = 60.0 * kRadPerDeg;
  g.k_path = 0.02;
  g.k_orbit = 2.0;
  return g;
}

/// The follower's formulas from r and q alone (the code of follow_line before StraightLine).
FollowerCommand reference(const Vec3& r_N, const Vec3& q_N, const Vec3& p_N, double chi, const PathGains& gains) {
  FollowerCommand out;
  const double chi_q = unwrap_toward(std::atan2(q_N.y(), q_N.x()), chi);
  const Vec3 e_N = p_N - r_N;
  const double e_py = -std::sin(chi_q) * e_N.x() + std::cos(chi_q) * e_N.y();
  out.course = chi_q - gains.chi_inf * (2.0 / kPi) * std::atan(gains.k_path * e_py);
  out.cross_track = e_py;
  const double q_h = std::hypot(q_N.x(), q_N.y());
  const Vec3 n_N(q_N.y() / q_h, -q_N.x() / q_h, 0.0);
  const Vec3 s_N = e_N - e_N.dot(n_N) * n_N;
  out.down = r_N.z() + std::sqrt(s_N.x() * s_N.x() + s_N.y() * s_N.y()) * q_N.z() / q_h;
  return out;
}

TEST(StraightLine, HoldsTheLinesCourseItsSineCosineAndNormal) {
  const Vec3 q = Vec3(-3.0, 4.0, -1.0).normalized();
  const StraightLine line = make_straight_line(Vec3(1.0, 2.0, -3.0), q);
  EXPECT_EQ(line.r_N, Vec3(1.0, 2.0, -3.0));
  EXPECT_EQ(line.q_N, q);
  EXPECT_EQ(line.course, std::atan2(q.y(), q.x()));
  EXPECT_EQ(line.sin_course, std::sin(line.course));
  EXPECT_EQ(line.cos_course, std::cos(line.course));
  EXPECT_EQ(line.q_h, std::hypot(q.x(), q.y()));
  EXPECT_NEAR(line.n_N.dot(q), 0.0, 1e-15);  // horizontal normal to the line
  EXPECT_NEAR(line.n_N.norm(), 1.0, 1e-15);
  EXPECT_EQ(line.n_N.z(), 0.0);
}

TEST(StraightLine, FollowsBitForBitAsTheFormulasFromTheLineOnEveryCall) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const PathGains g = gains();
  int unwrapped = 0;
  for (int i = 0; i < 2000; ++i) {
    Vec3 q(unit(rng), unit(rng), 0.3 * unit(rng));
    if (std::hypot(q.x(), q.y()) < 1e-3) {
      continue;  // the follower needs a line that is not vertical
    }
    q.normalize();
    const Vec3 r(1000.0 * unit(rng), 1000.0 * unit(rng), -100.0 + 50.0 * unit(rng));
    const Vec3 p = r + Vec3(2000.0 * unit(rng), 2000.0 * unit(rng), 30.0 * unit(rng));
    // Courses up to three turns away from the line's: unwrap_toward then adds 2 pi k, k != 0.
    const double chi = std::atan2(q.y(), q.x()) + 3.0 * kPi * unit(rng) * (i % 3);
    const StraightLine line = make_straight_line(r, q);
    const FollowerCommand a = follow_line(line, p, chi, g);
    const FollowerCommand b = reference(r, q, p, chi, g);
    EXPECT_EQ(a.course, b.course) << i;
    EXPECT_EQ(a.cross_track, b.cross_track) << i;
    EXPECT_EQ(a.down, b.down) << i;
    EXPECT_EQ(a.roll_ff, 0.0);
    const FollowerCommand c = follow_line(r, q, p, chi, g);  // the (r, q) form: the same
    EXPECT_EQ(c.course, b.course) << i;
    EXPECT_EQ(c.down, b.down) << i;
    unwrapped += unwrap_toward(line.course, chi) != line.course ? 1 : 0;
  }
  EXPECT_GT(unwrapped, 500);  // both branches were exercised
}

TEST(UnwrapToward, IsTheRoundFormulaBitForBit) {
  // a + 2 pi round((ref - a) / (2 pi)), std::round's zeros of either sign included.
  const auto formula = [](double a, double ref) { return a + 2.0 * kPi * std::round((ref - a) / (2.0 * kPi)); };
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-20.0, 20.0);
  for (int i = 0; i < 100000; ++i) {
    const double a = angle(rng), ref = i % 2 == 0 ? a + 0.999 * kPi * (angle(rng) / 20.0) : angle(rng);
    const double u = unwrap_toward(a, ref), f = formula(a, ref);
    ASSERT_EQ(u, f) << a << " " << ref;
    ASSERT_EQ(std::signbit(u), std::signbit(f)) << a << " " << ref;
  }
  for (const double a : {0.0, -0.0, kPi, -kPi}) {
    for (const double ref : {0.0, -0.0, 1e-300, -1e-300, kPi, -kPi, 3.0 * kPi, -3.0 * kPi}) {
      EXPECT_EQ(unwrap_toward(a, ref), formula(a, ref)) << a << " " << ref;
      EXPECT_EQ(std::signbit(unwrap_toward(a, ref)), std::signbit(formula(a, ref))) << a << " " << ref;
    }
  }
}

}  // namespace
}  // namespace uavdyn
