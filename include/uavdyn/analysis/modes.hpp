#pragma once
/// @file
/// Modal analysis of the decoupled linear models: eigenvalues and eigenvectors, each mode named
/// (short period, phugoid, roll subsidence, spiral, Dutch roll) with its natural frequency,
/// damping ratio, time constant and time to half or double amplitude. docs/models.md, "Modes".
#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>
#include "uavdyn/analysis/linearize.hpp"

namespace uavdyn {

/// One mode: a real eigenvalue, or a complex pair (given once, with im > 0).
struct Mode {
  /// "short_period", "phugoid", "altitude" (the neutral height mode), "roll_subsidence",
  /// "spiral", "dutch_roll", "heading" (the neutral yaw mode), "roll_spiral" (roll and spiral
  /// coupled into an oscillation); an overdamped pair splits into two real modes of the same
  /// name. The naming rules are in docs/models.md, "Modes".
  std::string name;
  std::complex<double> eigenvalue;
  double wn = 0.0;             ///< natural frequency |lambda| (rad/s)
  double zeta = 0.0;           ///< damping ratio -re/|lambda| (1 or -1 for a real mode; NaN for lambda = 0)
  double time_constant = 0.0;  ///< -1/re (s); infinite for a neutral mode, negative when unstable
  /// Time to half amplitude ln2/(-re) when stable, to double amplitude ln2/re when unstable (s);
  /// infinite for a neutral mode.
  double time_to_half_or_double = 0.0;
  bool stable = true;          ///< re < 0 (a neutral mode counts as stable)
  Eigen::VectorXcd eigenvector;  ///< in the linear model's state order, largest entry scaled to 1
  std::vector<std::string> state_names;
};

/// Modes of the longitudinal model (from longitudinal()): short period, phugoid, altitude, in
/// that order. An eigenvalue below 1e-9 of the largest |lambda| is reported as 0. Empty when A is
/// not finite; throws ConfigError when A is not 5x5.
std::vector<Mode> calc_longitudinal_modes(const LinearModel& lon);
/// Modes of the lateral-directional model (from lateral()): roll subsidence, Dutch roll, spiral
/// (or Dutch roll and roll_spiral), heading, in that order; otherwise as above.
std::vector<Mode> calc_lateral_modes(const LinearModel& lat);

}  // namespace uavdyn
