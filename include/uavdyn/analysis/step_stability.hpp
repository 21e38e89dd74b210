#pragma once
/// @file
/// Whether the fixed-step classical RK4 is stable for a model at a step size: the step must keep
/// every mode of the model that does not grow from being amplified by the integrator. One step of
/// RK4 multiplies a mode of eigenvalue lambda by R(h lambda), R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24
/// (Hairer & Wanner, "Solving Ordinary Differential Equations II", section IV.2); the exact flow
/// multiplies it by exp(h lambda). The step is too large when |R(h lambda)| > max(1, |exp(h lambda)|)
/// for some eigenvalue of the Jacobian: then a decaying mode (an actuator lag, a damped short
/// period) grows instead, and a run "completes" with an absurd state. For real lambda < 0 the limit
/// is h |lambda| < 2.785; on the imaginary axis h |lambda| < 2.828.
///
/// The Jacobian is that of the quaternion-form linearization at the given state and commands
/// (linearize, uavdyn/analysis/linearize.hpp), less its one eigenvalue that is not physics, the
/// quaternion norm's correction at -2 kQuaternionNormGain (renormalized after every step, it never
/// accumulates): a check at the start of a run, not a guarantee for states far from it.

#include <complex>

#include "uavdyn/vocabulary/controls.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/vocabulary/state_vector.hpp"

namespace uavdyn {

/// The outcome of check_rk4_step.
struct Rk4StepCheck {
  bool stable = true;                 ///< the step is within largest_stable_step
  double largest_stable_step = 0.0;   ///< (s); +inf when no mode limits the step
  std::complex<double> eigenvalue{};  ///< the eigenvalue that sets largest_stable_step (1/s)
};

/// |R(z)|, the magnitude of RK4's amplification factor for h lambda = z.
double calc_rk4_amplification(std::complex<double> z);

/// Checks the RK4 step `h` (s) for `model` at (x, u), as described above.
Rk4StepCheck check_rk4_step(const Model& model, const StateVector& x, const Controls& u, double h);

}  // namespace uavdyn
