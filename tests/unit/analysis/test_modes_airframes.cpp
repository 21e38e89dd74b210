// The modes of every bundled airframe are physically sensible: the five classic modes appear,
// each with the character the flight-mechanics textbooks give it, and the phugoid has
// Lanchester's approximation sqrt(2) g / V (the frequency of an exchange of height and speed at
// constant angle of attack and no drag, as in Etkin & Reid's "Dynamics of Flight"; a clean
// airframe's phugoid stays within some 15 % of it).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "trim_fixture.hpp"
#include "uavdyn/analysis/linearize.hpp"
#include "uavdyn/analysis/modes.hpp"
#include "uavdyn/analysis/trim.hpp"

namespace uavdyn {
namespace {

struct Case {
  const char* airframe;
  double airspeed;  // m/s, inside the airframe's trim envelope
};

std::map<std::string, Mode> modes_of(const Case& c) {
  const Model m = test::book_model(c.airframe);
  const TrimResult r = trim(m, TrimSpec::steady(c.airspeed));
  EXPECT_TRUE(r.converged) << c.airframe << ": " << r.message;
  LinearizeOptions options;
  options.form = AttitudeForm::euler;
  const LinearModel euler = linearize(m, r.state, r.controls, options);
  std::map<std::string, Mode> out;
  for (const auto& list : {calc_longitudinal_modes(longitudinal(euler)), calc_lateral_modes(lateral(euler))}) {
    for (const Mode& mode : list) {
      EXPECT_EQ(out.count(mode.name), 0u) << c.airframe << ": two modes named " << mode.name;
      out[mode.name] = mode;
    }
  }
  return out;
}

TEST(ModesOfBundledAirframes, ArePhysicallySensible) {
  for (const Case c : {Case{"aerosonde", 25.0}, Case{"aerosonde-2012", 25.0}, Case{"zagi", 15.0}}) {
    SCOPED_TRACE(c.airframe);
    std::map<std::string, Mode> modes = modes_of(c);
    for (const char* name : {"short_period", "phugoid", "roll_subsidence", "dutch_roll", "spiral", "altitude", "heading"}) {
      ASSERT_EQ(modes.count(name), 1u) << name;
    }
    const Mode& sp = modes["short_period"];
    const Mode& ph = modes["phugoid"];
    // Short period: a damped oscillation, much faster than the phugoid.
    EXPECT_GT(sp.eigenvalue.imag(), 0.0);
    EXPECT_TRUE(sp.stable);
    EXPECT_GT(sp.zeta, 0.2);
    EXPECT_LT(sp.zeta, 1.0);
    EXPECT_GT(sp.wn, 4.0 * ph.wn);
    // Phugoid: lightly damped, near Lanchester's frequency.
    EXPECT_GT(ph.eigenvalue.imag(), 0.0);
    EXPECT_GT(ph.zeta, 0.0);
    EXPECT_LT(ph.zeta, 0.5);
    EXPECT_NEAR(ph.wn / (std::sqrt(2.0) * test::kBookGravity / c.airspeed), 1.0, 0.15);
    // Roll subsidence: fast, real and stable; the spiral real and slow; the Dutch roll oscillatory.
    const Mode& roll = modes["roll_subsidence"];
    EXPECT_EQ(roll.eigenvalue.imag(), 0.0);
    EXPECT_TRUE(roll.stable);
    EXPECT_LT(roll.time_constant, 0.5);
    const Mode& spiral = modes["spiral"];
    EXPECT_EQ(spiral.eigenvalue.imag(), 0.0);
    EXPECT_LT(std::abs(spiral.eigenvalue.real()), 0.2 * std::abs(roll.eigenvalue.real()));
    const Mode& dutch = modes["dutch_roll"];
    EXPECT_GT(dutch.eigenvalue.imag(), 0.0);
    EXPECT_GT(dutch.zeta, 0.0);
    // The neutral modes of constant air and gravity: height and heading.
    EXPECT_LT(std::abs(modes["altitude"].eigenvalue), 1e-6);
    EXPECT_LT(std::abs(modes["heading"].eigenvalue), 1e-6);
  }
}

// The current mavsim Aerosonde is spirally unstable (published pole +0.0894 1/s), the 2012 book's
// is not.
TEST(ModesOfBundledAirframes, AerosondeSpiralStability) {
  EXPECT_FALSE(modes_of({"aerosonde", 25.0})["spiral"].stable);
  EXPECT_TRUE(modes_of({"aerosonde-2012", 25.0})["spiral"].stable);
}

}  // namespace
}  // namespace uavdyn
