// Tests of uavdyn/analysis/modes.hpp: mavsim's published A matrices of the Aerosonde give the
// published modes; matrices built from chosen eigenvalues (block forms turned by a similarity
// transform) give those eigenvalues back with the names of the documented rules, including the
// degenerate cases.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "published_aerosonde.hpp"
#include "uavdyn/analysis/modes.hpp"
#include "uavdyn/core/error.hpp"

namespace uavdyn {
namespace {

const std::vector<std::string> kLonNames = {"u_mps", "w_mps", "q_radps", "pitch_rad", "h_m"};
const std::vector<std::string> kLatNames = {"v_mps", "p_radps", "r_radps", "roll_rad", "yaw_rad"};

LinearModel with_A(const Eigen::MatrixXd& A, const std::vector<std::string>& names) {
  LinearModel lm;
  lm.A = A;
  lm.B = Eigen::MatrixXd::Zero(5, 2);
  lm.state_names = names;
  return lm;
}

const Mode& find(const std::vector<Mode>& modes, const std::string& name, int nth = 0) {
  for (const Mode& m : modes) {
    if (m.name == name && nth-- == 0) {
      return m;
    }
  }
  static const Mode none{};
  ADD_FAILURE() << "no mode " << name;
  return none;
}

/// Every mode's eigenvector is an eigenvector of A for its eigenvalue, with the largest entry 1.
void expect_eigenvectors(const Eigen::MatrixXd& A, const std::vector<Mode>& modes) {
  for (const Mode& m : modes) {
    const Eigen::VectorXcd residual = A.cast<std::complex<double>>() * m.eigenvector - m.eigenvalue * m.eigenvector;
    EXPECT_LT(residual.norm(), 1e-10 * (1.0 + A.norm())) << m.name;
    EXPECT_NEAR(m.eigenvector.cwiseAbs().maxCoeff(), 1.0, 1e-15) << m.name;
    Eigen::Index k = 0;
    m.eigenvector.cwiseAbs().maxCoeff(&k);
    EXPECT_EQ(m.eigenvector[k], std::complex<double>(1.0, 0.0)) << m.name;
  }
}

// ------------------------------------------------------------------------------------------------
// mavsim's published matrices

// eigenvalues_of_published_A (numpy, 16 digits) and modes_summary (4-5 digits).
TEST(ModesPublished, LongitudinalModesOfThePublishedMatrix) {
  const Eigen::MatrixXd A = published::to_matrix(published::kALon);
  const std::vector<Mode> modes = calc_longitudinal_modes(with_A(A, kLonNames));
  ASSERT_EQ(modes.size(), 3u);
  const Mode& sp = find(modes, "short_period");
  const Mode& ph = find(modes, "phugoid");
  const Mode& alt = find(modes, "altitude");
  // Another eigensolver on the same matrix: agreement to rounding (the eigenvalues are well
  // conditioned; 1e-12 relative).
  EXPECT_NEAR(sp.eigenvalue.real(), -4.878594000304295, 1e-11);
  EXPECT_NEAR(sp.eigenvalue.imag(), 9.869560011382497, 1e-11);
  EXPECT_NEAR(ph.eigenvalue.real(), -0.10412627469570124, 1e-12);
  EXPECT_NEAR(ph.eigenvalue.imag(), 0.48883021655293274, 1e-12);
  EXPECT_NEAR(sp.wn, 11.009491098051969, 1e-11);
  EXPECT_NEAR(sp.zeta, 0.4431262041864513, 1e-12);
  EXPECT_NEAR(ph.wn, 0.49979722057769765, 1e-12);
  EXPECT_NEAR(ph.zeta, 0.20833704232157477, 1e-12);
  // modes_summary, to its printed digits (half a unit of the last one).
  EXPECT_NEAR(sp.wn, 11.0095, 0.5e-4);
  EXPECT_NEAR(sp.zeta, 0.4431, 0.5e-4);
  EXPECT_NEAR(ph.wn, 0.4998, 0.5e-4);
  EXPECT_NEAR(ph.zeta, 0.2083, 0.5e-4);
  EXPECT_TRUE(sp.stable);
  EXPECT_TRUE(ph.stable);
  EXPECT_NEAR(sp.time_to_half_or_double, std::log(2.0) / 4.878594000304295, 1e-12);
  // The altitude mode: the zero column of h gives lambda = 0, eigenvector e_h.
  EXPECT_EQ(alt.eigenvalue, std::complex<double>(0.0, 0.0));
  EXPECT_EQ(alt.wn, 0.0);
  EXPECT_TRUE(std::isnan(alt.zeta));
  EXPECT_EQ(alt.time_constant, std::numeric_limits<double>::infinity());
  EXPECT_EQ(alt.time_to_half_or_double, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(alt.stable);
  EXPECT_NEAR(std::abs(alt.eigenvector[4]), 1.0, 1e-15);
  EXPECT_LT(alt.eigenvector.head<4>().norm(), 1e-12);
  EXPECT_EQ(sp.state_names, kLonNames);
  expect_eigenvectors(A, modes);
}

TEST(ModesPublished, LateralModesOfThePublishedMatrix) {
  const Eigen::MatrixXd A = published::to_matrix(published::kALat);
  const std::vector<Mode> modes = calc_lateral_modes(with_A(A, kLatNames));
  ASSERT_EQ(modes.size(), 4u);
  EXPECT_EQ(modes[0].name, "roll_subsidence");
  EXPECT_EQ(modes[1].name, "dutch_roll");
  EXPECT_EQ(modes[2].name, "spiral");
  EXPECT_EQ(modes[3].name, "heading");
  const Mode& roll = modes[0];
  const Mode& dr = modes[1];
  const Mode& spiral = modes[2];
  EXPECT_NEAR(roll.eigenvalue.real(), -22.441615231656172, 1e-11);
  EXPECT_EQ(roll.eigenvalue.imag(), 0.0);
  EXPECT_NEAR(dr.eigenvalue.real(), -1.1405115606743648, 1e-12);
  EXPECT_NEAR(dr.eigenvalue.imag(), 4.655113840053438, 1e-12);
  EXPECT_NEAR(dr.wn, 4.79279161698993, 1e-12);
  EXPECT_NEAR(dr.zeta, 0.23796393664005216, 1e-12);
  EXPECT_NEAR(spiral.eigenvalue.real(), 0.08935997400491755, 1e-12);
  // modes_summary
  EXPECT_NEAR(roll.eigenvalue.real(), -22.4416, 0.5e-4);
  EXPECT_NEAR(dr.wn, 4.7928, 0.5e-4);
  EXPECT_NEAR(dr.zeta, 0.238, 0.5e-3);
  EXPECT_NEAR(spiral.eigenvalue.real(), 0.08936, 0.5e-5);
  // Real modes: zeta = -sign(re); the spiral is unstable and doubles in ln 2 / 0.08936 s.
  EXPECT_EQ(roll.zeta, 1.0);
  EXPECT_TRUE(roll.stable);
  EXPECT_NEAR(roll.time_constant, 1.0 / 22.441615231656172, 1e-14);
  EXPECT_EQ(spiral.zeta, -1.0);
  EXPECT_FALSE(spiral.stable);
  EXPECT_NEAR(spiral.time_to_half_or_double, std::log(2.0) / 0.08935997400491755, 1e-9);
  EXPECT_NEAR(spiral.time_to_half_or_double, std::log(2.0) / 0.08936, 0.5e-5 * std::log(2.0) / (0.08936 * 0.08936));
  EXPECT_NEAR(spiral.time_constant, -1.0 / 0.08935997400491755, 1e-9);
  EXPECT_EQ(modes[3].eigenvalue, std::complex<double>(0.0, 0.0));
  expect_eigenvectors(A, modes);
}

// ------------------------------------------------------------------------------------------------
// Matrices with chosen eigenvalues: blocks [[re, im], [-im, re]] and reals on the diagonal, turned
// by a fixed, well-conditioned similarity transform T (A = T D T^-1).

Eigen::MatrixXd with_eigenvalues(const std::vector<std::complex<double>>& pairs, const std::vector<double>& reals) {
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(5, 5);
  int k = 0;
  for (const auto& p : pairs) {
    D(k, k) = p.real();
    D(k, k + 1) = p.imag();
    D(k + 1, k) = -p.imag();
    D(k + 1, k + 1) = p.real();
    k += 2;
  }
  for (double r : reals) {
    D(k, k) = r;
    ++k;
  }
  Eigen::MatrixXd T(5, 5);
  T << 1.0, 0.2, -0.1, 0.3, 0.0,  //
      0.1, 1.0, 0.2, -0.2, 0.1,   //
      -0.3, 0.1, 1.0, 0.1, 0.2,   //
      0.2, 0.0, -0.1, 1.0, -0.3,  //
      0.0, 0.3, 0.1, 0.2, 1.0;
  return T * D * T.inverse();
}

std::complex<double> pair_of(double wn, double zeta) { return {-zeta * wn, wn * std::sqrt(1.0 - zeta * zeta)}; }

constexpr double kTol = 1e-11;  // eigenvalues of a 5x5 with cond(T) ~ 2: rounding

TEST(ModesLongitudinal, TwoPairsAndAZeroAreShortPeriodPhugoidAltitude) {
  const Eigen::MatrixXd A = with_eigenvalues({pair_of(0.3, 0.05), pair_of(6.0, 0.7)}, {0.0});
  const std::vector<Mode> modes = calc_longitudinal_modes(with_A(A, kLonNames));
  ASSERT_EQ(modes.size(), 3u);
  EXPECT_EQ(modes[0].name, "short_period");
  EXPECT_EQ(modes[1].name, "phugoid");
  EXPECT_EQ(modes[2].name, "altitude");
  EXPECT_NEAR(modes[0].wn, 6.0, kTol);
  EXPECT_NEAR(modes[0].zeta, 0.7, kTol);
  EXPECT_GT(modes[0].eigenvalue.imag(), 0.0);
  EXPECT_NEAR(modes[1].wn, 0.3, kTol);
  EXPECT_NEAR(modes[1].zeta, 0.05, 1e-10);
  EXPECT_NEAR(modes[0].time_constant, 1.0 / (0.7 * 6.0), kTol);
  EXPECT_EQ(modes[2].wn, 0.0);
  expect_eigenvectors(A, modes);
}

TEST(ModesLongitudinal, OverdampedShortPeriodIsTwoRealModes) {
  // An aft CG or a high-alpha trim: the short period splits into two reals (-8, -3); the phugoid
  // stays a pair. wn of the reals as a second-order factor: sqrt(8 * 3) = 4.9 > 0.4.
  const Eigen::MatrixXd A = with_eigenvalues({pair_of(0.4, 0.1)}, {-8.0, -3.0, 0.0});
  const std::vector<Mode> modes = calc_longitudinal_modes(with_A(A, kLonNames));
  ASSERT_EQ(modes.size(), 4u);
  EXPECT_EQ(modes[0].name, "short_period");
  EXPECT_EQ(modes[1].name, "short_period");
  EXPECT_EQ(modes[2].name, "phugoid");
  EXPECT_EQ(modes[3].name, "altitude");
  EXPECT_NEAR(modes[0].eigenvalue.real(), -8.0, kTol);
  EXPECT_NEAR(modes[1].eigenvalue.real(), -3.0, kTol);
  EXPECT_EQ(modes[0].eigenvalue.imag(), 0.0);
  EXPECT_EQ(modes[0].zeta, 1.0);
  EXPECT_NEAR(modes[1].time_constant, 1.0 / 3.0, kTol);
  EXPECT_NEAR(modes[1].time_to_half_or_double, std::log(2.0) / 3.0, kTol);
  EXPECT_NEAR(modes[2].wn, 0.4, kTol);
  expect_eigenvectors(A, modes);
}

TEST(ModesLongitudinal, OverdampedPhugoidIsTwoRealModes) {
  const Eigen::MatrixXd A = with_eigenvalues({pair_of(5.0, 0.5)}, {-0.2, 0.03, 0.0});
  const std::vector<Mode> modes = calc_longitudinal_modes(with_A(A, kLonNames));
  ASSERT_EQ(modes.size(), 4u);
  EXPECT_EQ(modes[0].name, "short_period");
  EXPECT_NEAR(modes[0].wn, 5.0, kTol);
  EXPECT_EQ(modes[1].name, "phugoid");
  EXPECT_EQ(modes[2].name, "phugoid");
  EXPECT_NEAR(modes[1].eigenvalue.real(), -0.2, kTol);
  EXPECT_NEAR(modes[2].eigenvalue.real(), 0.03, kTol);
  EXPECT_FALSE(modes[2].stable);
  EXPECT_EQ(modes[2].zeta, -1.0);
  EXPECT_NEAR(modes[2].time_constant, -1.0 / 0.03, 1e-8);
  expect_eigenvectors(A, modes);
}

TEST(ModesLongitudinal, FourRealsSplitByMagnitude) {
  const Eigen::MatrixXd A = with_eigenvalues({}, {-0.05, -9.0, -0.3, -2.0, 0.0});
  const std::vector<Mode> modes = calc_longitudinal_modes(with_A(A, kLonNames));
  ASSERT_EQ(modes.size(), 5u);
  const double expected[4] = {-9.0, -2.0, -0.3, -0.05};
  const char* names[4] = {"short_period", "short_period", "phugoid", "phugoid"};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(modes[static_cast<size_t>(k)].name, names[k]);
    EXPECT_NEAR(modes[static_cast<size_t>(k)].eigenvalue.real(), expected[k], kTol);
  }
  EXPECT_EQ(modes[4].name, "altitude");
}

TEST(ModesLongitudinal, SlowRealAltitudeModeIsNotRoundedToZero) {
  // With a density gradient the height column is not zero and the altitude mode is a slow real
  // eigenvalue (here -2e-4 1/s): it is kept as it is.
  const Eigen::MatrixXd A = with_eigenvalues({pair_of(0.5, 0.1), pair_of(10.0, 0.5)}, {-2e-4});
  const std::vector<Mode> modes = calc_longitudinal_modes(with_A(A, kLonNames));
  const Mode& alt = find(modes, "altitude");
  EXPECT_NEAR(alt.eigenvalue.real(), -2e-4, 1e-13);
  EXPECT_NEAR(alt.time_constant, 5000.0, 1e-5);
  EXPECT_EQ(alt.zeta, 1.0);
}

TEST(ModesLateral, FourRealsGiveAnOverdampedDutchRoll) {
  const Eigen::MatrixXd A = with_eigenvalues({}, {-15.0, -2.0, -1.0, -0.01, 0.0});
  const std::vector<Mode> modes = calc_lateral_modes(with_A(A, kLatNames));
  ASSERT_EQ(modes.size(), 5u);
  EXPECT_EQ(modes[0].name, "roll_subsidence");
  EXPECT_NEAR(modes[0].eigenvalue.real(), -15.0, kTol);
  EXPECT_EQ(modes[1].name, "dutch_roll");
  EXPECT_NEAR(modes[1].eigenvalue.real(), -2.0, kTol);
  EXPECT_EQ(modes[2].name, "dutch_roll");
  EXPECT_NEAR(modes[2].eigenvalue.real(), -1.0, kTol);
  EXPECT_EQ(modes[3].name, "spiral");
  EXPECT_NEAR(modes[3].eigenvalue.real(), -0.01, kTol);
  EXPECT_EQ(modes[4].name, "heading");
  expect_eigenvectors(A, modes);
}

TEST(ModesLateral, TwoPairsGiveDutchRollAndACoupledRollSpiral) {
  // Roll and spiral coupled into a slow oscillation (wn 1.2), the Dutch roll faster (wn 3).
  const Eigen::MatrixXd A = with_eigenvalues({pair_of(1.2, 0.6), pair_of(3.0, 0.15)}, {0.0});
  const std::vector<Mode> modes = calc_lateral_modes(with_A(A, kLatNames));
  ASSERT_EQ(modes.size(), 3u);
  EXPECT_EQ(modes[0].name, "dutch_roll");
  EXPECT_NEAR(modes[0].wn, 3.0, kTol);
  EXPECT_NEAR(modes[0].zeta, 0.15, kTol);
  EXPECT_EQ(modes[1].name, "roll_spiral");
  EXPECT_NEAR(modes[1].wn, 1.2, kTol);
  EXPECT_EQ(modes[2].name, "heading");
  expect_eigenvectors(A, modes);
}

TEST(Modes, WrongSizeThrowsAndNonFiniteGivesNoModes) {
  LinearModel lm = with_A(Eigen::MatrixXd::Identity(4, 4), kLonNames);
  EXPECT_THROW(calc_longitudinal_modes(lm), ConfigError);
  EXPECT_THROW(calc_lateral_modes(lm), ConfigError);
  lm.A = Eigen::MatrixXd::Identity(5, 5);
  lm.A(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(calc_longitudinal_modes(lm).empty());
  EXPECT_TRUE(calc_lateral_modes(lm).empty());
}

TEST(Modes, UndampedPairIsNeutrallyStable) {
  const Eigen::MatrixXd A = with_eigenvalues({pair_of(2.0, 0.0), pair_of(8.0, 0.4)}, {0.0});
  const std::vector<Mode> modes = calc_longitudinal_modes(with_A(A, kLonNames));
  const Mode& ph = find(modes, "phugoid");
  EXPECT_NEAR(ph.wn, 2.0, kTol);
  EXPECT_NEAR(ph.zeta, 0.0, 1e-12);
}

}  // namespace
}  // namespace uavdyn
