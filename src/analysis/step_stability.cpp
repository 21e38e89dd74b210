#include "uavdyn/analysis/step_stability.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "uavdyn/analysis/linearize.hpp"
#include "uavdyn/dynamics/rigid_body.hpp"

namespace uavdyn {

namespace {

/// Whether RK4 at step h amplifies the mode lambda more than its exact flow does (relative slack
/// 1e-9 for the rounding of R and of the eigenvalue).
bool amplifies(std::complex<double> lambda, double h) {
  const std::complex<double> z = h * lambda;
  return calc_rk4_amplification(z) > std::max(1.0, std::exp(z.real())) * (1.0 + 1e-9);
}

/// The largest step at which `lambda` is not amplified: doubling to the first amplified step,
/// then bisection (the stability region meets each ray from 0 in one interval).
double largest_step_for(std::complex<double> lambda) {
  const double scale = 1.0 / std::abs(lambda);
  double lo = 0.0, hi = 1e-3 * scale;
  for (int i = 0; i < 64 && !amplifies(lambda, hi); ++i) {
    lo = hi;
    hi *= 2.0;
  }
  if (!amplifies(lambda, hi)) {
    return std::numeric_limits<double>::infinity();  // RK4 never amplifies it (e.g. a growing real mode)
  }
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (amplifies(lambda, mid) ? hi : lo) = mid;
  }
  return lo;
}

}  // namespace

double calc_rk4_amplification(std::complex<double> z) {
  return std::abs(1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0))));
}

Rk4StepCheck check_rk4_step(const Model& model, const StateVector& x, const Controls& u, double h) {
  const LinearModel lin = linearize(model, x, u);
  Rk4StepCheck check;
  check.largest_stable_step = std::numeric_limits<double>::infinity();
  if (!lin.A.allFinite()) {
    return check;  // the run itself reports a non-finite derivative with its variable
  }
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(lin.A, false);
  if (solver.info() != Eigen::Success) {
    return check;
  }
  // The quaternion form has one mode more than the physics, the norm's correction at
  // -2 kQuaternionNormGain (linearize.hpp); the run renormalizes q after every step, so that mode
  // never accumulates and does not limit the step.
  const std::complex<double> norm_mode(-2.0 * kQuaternionNormGain, 0.0);
  bool norm_mode_skipped = false;
  for (const std::complex<double>& lambda : solver.eigenvalues()) {
    if (std::abs(lambda) == 0.0) {
      continue;
    }
    if (!norm_mode_skipped && std::abs(lambda - norm_mode) <= 1e-6 * kQuaternionNormGain) {
      norm_mode_skipped = true;
      continue;
    }
    const double limit = largest_step_for(lambda);
    if (limit < check.largest_stable_step) {
      check.largest_stable_step = limit;
      check.eigenvalue = lambda;
    }
  }
  check.stable = h <= check.largest_stable_step;
  return check;
}

}  // namespace uavdyn
