#pragma once
/// @file
/// Central differences and the step rule of the analysis code (docs/models.md, "Linearization").
///
/// Step: h = kStepFactor * max(|x|, scale) for a relative rule, h = kStepFactor * scale for an
/// absolute one. kStepFactor = cbrt(eps) balances the truncation error of a central difference,
/// h^2 |f'''| / 6, against its rounding error, eps |f| / h: for a function that varies on the
/// scale L the best step is about cbrt(eps) L, and the relative error is then about
/// eps^(2/3) = 4e-11. The scale of each kind of variable is its L, given below with its reason.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "uavdyn/math/euler.hpp"

namespace uavdyn::internal {

/// cbrt(2^-52), the cube root of the double epsilon.
inline constexpr double kStepFactor = 6.0554544523933395e-06;

/// How the step of one variable is chosen.
struct StepRule {
  double scale = 1.0;    ///< the variable's scale of variation, in its unit
  bool relative = true;  ///< the step grows with |x| beyond the scale
  double calc_step(double x) const { return kStepFactor * (relative ? std::max(std::abs(x), scale) : scale); }
};

/// Positions (m), absolute: the air, gravity and wind vary over kilometres (scale height 8.4 km,
/// lapse-rate layers of 1 km and more, the Earth's radius), and the magnitude of a position is a
/// distance from an arbitrary origin (6.4e6 m in ECEF) that says nothing about that variation.
/// h = 6 mm.
inline constexpr StepRule kPositionStep{1e3, false};
/// Velocities (m/s), relative with 1 m/s: the forces vary with the airspeed on its own scale
/// (Va), and with alpha and beta as a component changes by a fraction of Va.
inline constexpr StepRule kVelocityStep{1.0, true};
/// Angles (rad) and quaternion components (-), absolute: trigonometric functions vary on the
/// scale 1; the yaw's magnitude (up to pi) is as arbitrary as a position's.
inline constexpr StepRule kAngleStep{1.0, false};
/// Body rates (rad/s), relative with 1 rad/s: the forces are linear in the rates, the inertial
/// coupling quadratic (central differences are exact for both, up to rounding).
inline constexpr StepRule kRateStep{1.0, true};
/// Extra states (actuator positions in rad, rotor speeds in rad/s, turbulence filter states),
/// relative with 1 in the state's unit: a rotor at 300-700 rad/s gets a relative step.
inline constexpr StepRule kExtraStateStep{1.0, true};
/// Inputs: surface deflections (rad) and throttle (0..1), relative with 1 (the throttle's range).
inline constexpr StepRule kInputStep{1.0, true};

/// Central-difference Jacobian of f at x0: column j is (f(x0 + h_j e_j) - f(x0 - h_j e_j)) divided
/// by the difference of the two arguments as they are represented (so that the rounding of
/// x0 +- h_j does not enter the slope). Rows flagged in `angle_rows` are angles: their
/// differences are wrapped into (-pi, pi], so that a yaw near +-pi gives its rate, not 2 pi / h.
/// @param f maps an Eigen::VectorXd of x0's size to an Eigen::VectorXd (the same size at every call)
template <class F>
Eigen::MatrixXd calc_central_jacobian(const F& f, const Eigen::VectorXd& x0, const std::vector<StepRule>& rules,
                                      const std::vector<bool>& angle_rows) {
  const Eigen::Index n = x0.size();
  Eigen::MatrixXd J;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double h = rules[static_cast<size_t>(j)].calc_step(x0[j]);
    Eigen::VectorXd xp = x0, xm = x0;
    xp[j] += h;
    xm[j] -= h;
    Eigen::VectorXd diff = f(xp) - f(xm);
    for (Eigen::Index i = 0; i < diff.size(); ++i) {
      if (angle_rows[static_cast<size_t>(i)]) {
        diff[i] = wrap_pi(diff[i]);
      }
    }
    if (j == 0) {
      J.resize(diff.size(), n);
    }
    J.col(j) = diff / (xp[j] - xm[j]);
  }
  return J;
}

/// Central-difference slope of a scalar function of a perturbation d: (f(h) - f(-h)) / (2 h).
template <class F>
double calc_central_slope(const F& f, double h) {
  return (f(h) - f(-h)) / (2.0 * h);
}

}  // namespace uavdyn::internal
