#pragma once
/// @file
/// Time integrators of the `sim` area: fixed-step classical Runge-Kutta (RK4) and the adaptive
/// Dormand-Prince 5(4) pair with FSAL, mixed absolute/relative error control, a step-size
/// controller (I or PI) and the order-4 dense output of Hairer's DOPRI5 code.
///
/// Both integrators are templates on the derivative callable `f(t, x, xdot)` (see
/// DerivativeFunction), so the call of the dynamics inlines and no `std::function` sits in the hot
/// loop. All vectors are StateVector (inline storage of at most kMaxStates entries): no step
/// allocates on the heap, and nothing here does I/O.
///
/// Post-step projection is NOT part of the integrators: they are generic in the state. The
/// simulator renormalizes the attitude quaternion block after each accepted step, q <- q / |q|
/// (through DormandPrince45::project, or directly on its own state for rk4_step), and normalizes
/// dense-output values of the quaternion when it logs them.
///
/// Sources:
/// - Kutta (1901); Hairer, Norsett & Wanner, "Solving Ordinary Differential Equations I",
///   2nd ed. (1993) [HNW], sec. II.1, Table 1.2 (the classical RK4 tableau).
/// - Dormand & Prince, "A family of embedded Runge-Kutta formulae", J. Comp. Appl. Math. 6 (1980)
///   19-26; [HNW] sec. II.5, Table 5.2 (tableau), sec. II.4 (error norm, step-size control,
///   starting step size), sec. II.6 (dense output), vol. II sec. IV.2 (PI control); the DOPRI5
///   Fortran code of Hairer & Wanner (coefficients E1..E7, D1..D7, subroutines HINIT and CONTD5,
///   PI control with parameter BETA).

#include <algorithm>
#include <cmath>
#include <concepts>
#include <limits>

#include "uavdyn/vocabulary/state_vector.hpp"

namespace uavdyn {

/// A derivative function of an ODE x' = f(t, x): called as `f(t, x, xdot)` with the time t (s),
/// the state x and an output vector xdot that it fills with dx/dt, of the same size as x (the
/// integrators size xdot to x.size() before the call). It must not keep references to x or xdot,
/// and should not allocate (a lambda capturing the model and the controls by reference is the
/// usual form).
template <class F>
concept DerivativeFunction = std::invocable<F&, double, const StateVector&, StateVector&>;

/// Outcome of one integrator step. A numerical failure is a status, never an exception.
enum class StepStatus {
  ok,              ///< the step was accepted; (t, x) advanced
  step_too_small,  ///< the controller asked for a step below the minimum (h_min, or 16 ulp of t)
  nonfinite,       ///< the derivative or the new state contained NaN or Inf
  invalid_call,    ///< step() before init(), or t_limit not after t()
};

/// Lower-case name of a status ("ok", "step_too_small", "nonfinite", "invalid_call").
const char* to_string(StepStatus status);

/// True when every entry of x is finite. x_i * 0 is 0 for a finite x_i and NaN for an infinite
/// or NaN one, so the sum of the products is 0 exactly when all are finite: the same answer as
/// Eigen's allFinite() in one vectorised pass (allFinite's reduction is a scalar loop).
inline bool all_finite(const StateVector& x) { return (x.array() * 0.0).sum() == 0.0; }

// ------------------------------------------------------------------------------------------------
// Classical fourth-order Runge-Kutta
// ------------------------------------------------------------------------------------------------

/// Work vectors of rk4_step: the four stage derivatives and the stage / candidate state. Keep one
/// per integrated state and reuse it; its vectors are StateVector, so it never allocates.
struct Rk4Workspace {
  StateVector k1;     ///< f(t, x)
  StateVector k2;     ///< f(t + h/2, x + h/2 k1)
  StateVector k3;     ///< f(t + h/2, x + h/2 k2)
  StateVector k4;     ///< f(t + h, x + h k3)
  StateVector x_tmp;  ///< stage argument, then the candidate x(t + h)
};

/// One step of the classical Runge-Kutta method ([HNW] II.1, Table 1.2; Kutta 1901):
///   k1 = f(t, x),              k2 = f(t + h/2, x + h/2 k1),
///   k3 = f(t + h/2, x + h/2 k2), k4 = f(t + h, x + h k3),
///   x(t + h) = x + h/6 (k1 + 2 k2 + 2 k3 + k4),
/// global error O(h^4). Four evaluations of f, no heap allocation.
/// @param f derivative function (DerivativeFunction)
/// @param t time (s), advanced to t + h on success. For long runs prefer to set t = t0 + i h from
///          the step count after each step rather than accumulate round-off in t.
/// @param x state, advanced in place on success
/// @param h step size (s), > 0 (not checked in the hot loop)
/// @param ws reused work vectors
/// @return StepStatus::ok, or StepStatus::nonfinite when the candidate state has a NaN or Inf; then
///         t and x are left unchanged.
template <DerivativeFunction F>
StepStatus rk4_step(F&& f, double& t, StateVector& x, double h, Rk4Workspace& ws) {
  const Eigen::Index n = x.size();
  ws.k1.resize(n);
  ws.k2.resize(n);
  ws.k3.resize(n);
  ws.k4.resize(n);
  const double h_half = 0.5 * h;
  f(t, x, ws.k1);
  ws.x_tmp = x + h_half * ws.k1;
  f(t + h_half, ws.x_tmp, ws.k2);
  ws.x_tmp = x + h_half * ws.k2;
  f(t + h_half, ws.x_tmp, ws.k3);
  ws.x_tmp = x + h * ws.k3;
  f(t + h, ws.x_tmp, ws.k4);
  ws.x_tmp = x + (h / 6.0) * (ws.k1 + 2.0 * ws.k2 + 2.0 * ws.k3 + ws.k4);
  if (!all_finite(ws.x_tmp)) {
    return StepStatus::nonfinite;
  }
  x = ws.x_tmp;
  t += h;
  return StepStatus::ok;
}

// ------------------------------------------------------------------------------------------------
// Dormand-Prince 5(4)
// ------------------------------------------------------------------------------------------------

/// Settings of DormandPrince45. All times in s. Checked by validate() (the constructor calls it).
struct DormandPrince45Settings {
  /// Relative tolerance (-), >= 0. Error scale per component ([HNW] II.4, eq. (4.10)):
  /// sc_i = atol_i + rtol_i max(|x_i(t)|, |x_i(t + h)|).
  double rtol = 1e-6;
  /// Absolute tolerance (in the units of each state component), > 0.
  double atol = 1e-9;
  /// Optional per-component relative tolerances; empty = rtol for every component. If set, its
  /// size must equal the state size (checked by init()), every entry finite and >= 0.
  StateVector rtol_per_component;
  /// Optional per-component absolute tolerances (a weight per state: e.g. m for positions, 1e-9
  /// for quaternion components); empty = atol for every component. Size = state size, entries > 0.
  StateVector atol_per_component;
  /// Largest step (s), > 0; infinity = no limit.
  double h_max = std::numeric_limits<double>::infinity();
  /// Smallest step the controller may ask for (s), >= 0 and <= h_max. Whatever its value, a step
  /// below 16 ulp of |t| (16 eps |t|) is also "too small", because t + h would not advance t by a
  /// resolvable amount. A step shortened to land on t_limit is exempt.
  double h_min = 0.0;
  /// First step (s); 0 = automatic (Hairer's starting-step algorithm, [HNW] II.4 "Starting Step
  /// Size", HINIT of DOPRI5). Finite and >= 0; capped by h_max.
  double h_initial = 0.0;
  /// Safety factor fac of the controller ([HNW] eq. (4.13)), in (0, 1).
  double safety = 0.9;
  /// Smallest step ratio h_new / h (facmin), in (0, 1].
  double factor_min = 0.2;
  /// Largest step ratio h_new / h (facmax), >= 1.
  double factor_max = 5.0;
  /// PI-control parameter beta ([HNW] vol. II, sec. IV.2; DOPRI5's BETA, which suggests 0.04),
  /// in [0, 0.2). 0 = the standard (integral) controller with exponent 1/5.
  double pi_beta = 0.0;

  /// Throws ConfigError naming the field, the value and the rule, e.g.
  /// "DormandPrince45Settings.rtol = -1: must be finite and >= 0".
  void validate() const;
};

/// Why the last failed step failed, and where (for the "when and which variable" message).
struct StepFailure {
  StepStatus status = StepStatus::ok;  ///< the failure; ok if no step has failed since init()
  double t = std::numeric_limits<double>::quiet_NaN();  ///< start of the failed step (s)
  double h = std::numeric_limits<double>::quiet_NaN();  ///< step size tried or asked for (s)
  /// nonfinite: time (s) of the evaluation of f that returned the first non-finite value (NaN if
  /// the non-finite value was the candidate state itself).
  double t_eval = std::numeric_limits<double>::quiet_NaN();
  /// nonfinite: index of the first non-finite component in that derivative (or in the candidate
  /// state); -1 otherwise.
  int component = -1;
};

/// Result of DormandPrince45::advance_to.
struct AdvanceResult {
  StepStatus status = StepStatus::ok;  ///< ok if t_end was reached
  double t = 0.0;                      ///< time reached (s); == t_end exactly when status is ok
  long steps = 0;                      ///< steps accepted in this call
};

/// Adaptive explicit Runge-Kutta pair of Dormand & Prince (1980), order 5 with an embedded order-4
/// error estimate, local extrapolation (the order-5 solution is propagated), FSAL (the 7th stage of
/// a step is the 1st of the next: 6 evaluations of f per attempted step), and a continuous
/// extension of order 4 for output at any time inside the last accepted step.
///
/// Tableau ([HNW] Table 5.2): c = (0, 1/5, 3/10, 4/5, 8/9, 1, 1);
///   a21 = 1/5; a3j = (3/40, 9/40); a4j = (44/45, -56/15, 32/9);
///   a5j = (19372/6561, -25360/2187, 64448/6561, -212/729);
///   a6j = (9017/3168, -355/33, 46732/5247, 49/176, -5103/18656);
///   b = a7j = (35/384, 0, 500/1113, 125/192, -2187/6784, 11/84, 0);
///   error weights e = b - b^ = (71/57600, 0, -71/16695, 71/1920, -17253/339200, 22/525, -1/40).
///
/// Error control ([HNW] II.4, eqs. (4.10)-(4.11)): with the local error estimate
///   err_i = h sum_j e_j k_j   and   sc_i = atol_i + rtol_i max(|x_i|, |x_new,i|),
///   err = sqrt( (1/n) sum_i (err_i / sc_i)^2 ),
/// the step is accepted when err <= 1.
///
/// Step-size controller ([HNW] eq. (4.13); PI form of DOPRI5, [HNW] vol. II sec. IV.2):
///   h_new = h min(factor_max, max(factor_min, safety err^-alpha err_old^beta)),
///   alpha = 1/5 - 0.75 beta, err_old = max(err of the previous accepted step, 1e-4);
/// after a rejection h_new = h max(factor_min, safety err^-alpha) and the step after a rejection
/// may not grow (h_new <= h). h_new <= h_max always.
///
/// Dense output (DOPRI5 subroutine CONTD5, the order-4 continuous extension; [HNW] II.6), for
/// theta = (t - t_prev) / h in [0, 1]:
///   x(t_prev + theta h) = r1 + theta (r2 + (1 - theta) (r3 + theta (r4 + (1 - theta) r5))),
///   r1 = x_prev, r2 = x - x_prev, r3 = h k1 - r2, r4 = r2 - h k7 - r3,
///   r5 = h (d1 k1 + d3 k3 + d4 k4 + d5 k5 + d6 k6 + d7 k7),
///   d1 = -12715105075/11282082432, d3 = 87487479700/32700410799,
///   d4 = -10690763975/1880347072, d5 = 701980252875/199316789632,
///   d6 = -1453857185/822651844, d7 = 69997945/29380423,
/// where k1 = f(t_prev, x_prev) and k7 = f(t, x). The error is O(h^5) per step (order 4); the
/// polynomial matches x_prev, x and both derivatives at the ends, and interpolate() returns x_prev
/// and x bit for bit there.
///
/// Integration is forward in time only. Typical use:
///   DormandPrince45 dp(settings);
///   dp.init(f, t0, x0);
///   while (dp.t() < t_end) {
///     if (dp.step(f, t_end) != StepStatus::ok) break;   // dp.last_failure() says why
///     dp.project([](StateVector& x) { normalize the quaternion block; });
///     for each output time t_out in (dp.t_prev(), dp.t()]: dp.interpolate(t_out, x_out);
///   }
/// No member function allocates after construction; step() and interpolate() do no I/O.
class DormandPrince45 {
 public:
  /// @param settings tolerances and step limits; validated here (throws ConfigError).
  explicit DormandPrince45(const DormandPrince45Settings& settings);

  /// Starts an integration at (t0, x0): evaluates k1 = f(t0, x0) and picks the first step
  /// (settings.h_initial, or Hairer's algorithm with one more evaluation of f: h0 = 0.01 |x0| /
  /// |f0| in the error norm (1e-6 if either is below 1e-5), an explicit Euler step of h0 to
  /// estimate |x''|, then h = min(100 h0, (0.01 / max(|f0|, |x''|))^(1/5), h_max)).
  /// Resets the counters and the failure record.
  /// Throws ConfigError if a per-component tolerance vector does not have x0.size() entries or if
  /// x0 is empty (configuration errors, found once before the run).
  /// @param t0 initial time (s), finite
  /// @param x0 initial state, 1..kMaxStates entries
  /// @return ok, nonfinite if x0 or f(t0, x0) is not finite, invalid_call if t0 is not finite.
  template <DerivativeFunction F>
  StepStatus init(F&& f, double t0, const StateVector& x0);

  /// Takes one accepted step from t() towards t_limit, never beyond it: the step is shortened to
  /// land exactly on t_limit when t_limit - t() <= 1.01 h (so that t() == t_limit bit for bit
  /// afterwards), repeating rejected attempts with smaller h as the controller says. When a step
  /// was shortened to land on t_limit without a rejection, the next step keeps the larger of the
  /// controller's new proposal and the step it had planned.
  /// On failure (t, x) stay at the last accepted step and last_failure() says why.
  /// @param t_limit time (s) the step must not pass; > t()
  /// @return ok, step_too_small, nonfinite, or invalid_call (no init(), or t_limit <= t()).
  template <DerivativeFunction F>
  StepStatus step(F&& f, double t_limit);

  /// Repeats step(f, t_end) until t() == t_end or a step fails. No projection between steps:
  /// use step() in a loop when the state needs one (the quaternion).
  /// @param t_end final time (s), >= t()
  template <DerivativeFunction F>
  AdvanceResult advance_to(F&& f, double t_end);

  /// Dense output: the state at time t inside the last accepted step, [t_prev(), t()], from the
  /// order-4 continuous extension (formula in the class comment). Exact copies of x_prev and x()
  /// at the ends. Before the first step, valid only at t == t().
  /// @param t time (s)
  /// @param out receives the interpolated state (resized to the state size)
  /// @return false (out untouched) before init() or when t is outside [t_prev(), t()].
  bool interpolate(double t, StateVector& out) const;

  /// Applies an in-place projection p(StateVector& x) to the current state, e.g. the simulator's
  /// quaternion renormalization q <- q / |q| after each accepted step. It must keep the size.
  /// The FSAL derivative f(t, x) is kept: a projection moves x by about the local error, which
  /// changes the next step by h L |dx| (L the Lipschitz constant), far below the tolerance, and
  /// saves one evaluation of f per step. The dense output of the last step keeps its unprojected
  /// polynomial inside the step; interpolate(t()) returns the projected x().
  template <class Projection>
  void project(Projection&& p) {
    p(x_);
  }

  double t() const { return t_; }             ///< time of the last accepted step (s)
  const StateVector& x() const { return x_; }  ///< state at t()
  double t_prev() const { return t_prev_; }   ///< start of the last accepted step (s)
  double h_last() const { return h_last_; }   ///< size of the last accepted step (s); 0 before one
  double h_next() const { return h_next_; }   ///< step the controller proposes next (s)
  long accepted_steps() const { return n_accepted_; }  ///< accepted steps since init()
  long rejected_steps() const { return n_rejected_; }  ///< rejected attempts since init()
  long evaluations() const { return n_evaluations_; }  ///< calls of f since init()
  const StepFailure& last_failure() const { return failure_; }  ///< last failed step, if any
  const DormandPrince45Settings& settings() const { return settings_; }  ///< validated settings

 private:
  // Tableau, [HNW] Table 5.2.
  static constexpr double c2 = 1.0 / 5.0, c3 = 3.0 / 10.0, c4 = 4.0 / 5.0, c5 = 8.0 / 9.0;
  static constexpr double a21 = 1.0 / 5.0;
  static constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
  static constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
  static constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0,
                          a53 = 64448.0 / 6561.0, a54 = -212.0 / 729.0;
  static constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0,
                          a64 = 49.0 / 176.0, a65 = -5103.0 / 18656.0;
  static constexpr double a71 = 35.0 / 384.0, a73 = 500.0 / 1113.0, a74 = 125.0 / 192.0,
                          a75 = -2187.0 / 6784.0, a76 = 11.0 / 84.0;
  static constexpr double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0,
                          e5 = -17253.0 / 339200.0, e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;
  static constexpr double d1 = -12715105075.0 / 11282082432.0,
                          d3 = 87487479700.0 / 32700410799.0,
                          d4 = -10690763975.0 / 1880347072.0,
                          d5 = 701980252875.0 / 199316789632.0,
                          d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
  static constexpr double kFloorUlps = 16.0;  // step floor in units of eps |t|
  static constexpr double kErrOldMin = 1e-4;  // DOPRI5's lower bound of err_old (FACOLD)

  // Non-template parts (src/sim/integrators.cpp).
  void prepare_(double t0, const StateVector& x0);  // sizes, tolerance vectors, counters
  double error_norm_(const StateVector& v) const;   // RMS of v_i / (atol_i + rtol_i |x0_i|)
  double h_floor_() const;
  StepStatus fail_(StepStatus status, double h);
  StepStatus fail_nonfinite_(double h, double t_end);  // scans k2..k7, then x_new_
  StepStatus fail_nonfinite_in_(const StateVector& v, double t_step, double h, double t_eval);

  template <DerivativeFunction F>
  double initial_step_(F& f);

  DormandPrince45Settings settings_;
  double alpha_ = 0.2;  // controller exponent 1/5 - 0.75 beta
  bool initialized_ = false;
  Eigen::Index n_ = 0;
  double t_ = 0.0, t_prev_ = 0.0, h_last_ = 0.0, h_next_ = 0.0, err_old_ = kErrOldMin;
  long n_accepted_ = 0, n_rejected_ = 0, n_evaluations_ = 0;
  StepFailure failure_;
  StateVector atol_, rtol_;                      // per component, filled by init()
  StateVector x_, x_prev_, x_stage_, x_new_;     // x_prev_ is r1 of the dense output
  StateVector k1_, k2_, k3_, k4_, k5_, k6_, k7_;  // stage derivatives
  StateVector r2_, r3_, r4_, r5_;                // dense-output coefficients of the last step
};

// ------------------------------------------------------------------------------------------------
// Template definitions
// ------------------------------------------------------------------------------------------------

template <DerivativeFunction F>
StepStatus DormandPrince45::init(F&& f, double t0, const StateVector& x0) {
  prepare_(t0, x0);  // throws ConfigError on size mismatch; sets initialized_ = false
  if (!std::isfinite(t0)) {
    return fail_(StepStatus::invalid_call, 0.0);
  }
  if (!x0.allFinite()) {
    return fail_nonfinite_in_(x0, t0, 0.0, std::numeric_limits<double>::quiet_NaN());
  }
  f(t0, x_, k1_);
  ++n_evaluations_;
  if (!k1_.allFinite()) {
    return fail_nonfinite_in_(k1_, t0, 0.0, t0);
  }
  double h = settings_.h_initial > 0.0 ? settings_.h_initial : initial_step_(f);
  h_next_ = std::min(h, settings_.h_max);
  initialized_ = true;
  return StepStatus::ok;
}

template <DerivativeFunction F>
double DormandPrince45::initial_step_(F& f) {
  // [HNW] II.4 "Starting Step Size" / DOPRI5 HINIT, with the RMS error norm of the book.
  const double d0 = error_norm_(x_);
  const double d1n = error_norm_(k1_);
  double h0 = (d0 < 1e-5 || d1n < 1e-5) ? 1e-6 : 0.01 * d0 / d1n;
  h0 = std::min(h0, settings_.h_max);
  x_stage_ = x_ + h0 * k1_;
  f(t_ + h0, x_stage_, k2_);
  ++n_evaluations_;
  x_stage_ = k2_ - k1_;
  const double d2 = error_norm_(x_stage_) / h0;  // estimate of |x''|
  const double d12 = std::max(d1n, d2);
  double h1 = 0.0;
  if (!std::isfinite(d2)) {
    h1 = std::max(1e-6, h0 * 1e-3);  // f not finite at x0 + h0 f0: start cautiously
  } else if (d12 <= 1e-15) {
    h1 = std::max(1e-6, h0 * 1e-3);
  } else {
    h1 = std::pow(0.01 / d12, 1.0 / 5.0);
  }
  return std::min({100.0 * h0, h1, settings_.h_max});
}

template <DerivativeFunction F>
StepStatus DormandPrince45::step(F&& f, double t_limit) {
  if (!initialized_ || !(t_limit > t_)) {
    return fail_(StepStatus::invalid_call, 0.0);
  }
  const double h_planned = std::min(h_next_, settings_.h_max);
  double h = h_planned;
  bool rejected = false;
  const double t0 = t_;
  for (;;) {
    // Land on t_limit when it is within 1.01 h (DOPRI5), so no sliver of a step remains.
    const double remaining = t_limit - t0;
    const bool clipped = 1.01 * h >= remaining;
    if (clipped) {
      h = remaining;
    } else if (h < h_floor_()) {
      return fail_(StepStatus::step_too_small, h);
    }
    const double t_end = clipped ? t_limit : t0 + h;

    x_stage_ = x_ + (h * a21) * k1_;
    f(t0 + c2 * h, x_stage_, k2_);
    x_stage_ = x_ + h * (a31 * k1_ + a32 * k2_);
    f(t0 + c3 * h, x_stage_, k3_);
    x_stage_ = x_ + h * (a41 * k1_ + a42 * k2_ + a43 * k3_);
    f(t0 + c4 * h, x_stage_, k4_);
    x_stage_ = x_ + h * (a51 * k1_ + a52 * k2_ + a53 * k3_ + a54 * k4_);
    f(t0 + c5 * h, x_stage_, k5_);
    x_stage_ = x_ + h * (a61 * k1_ + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_);
    f(t_end, x_stage_, k6_);
    x_new_ = x_ + h * (a71 * k1_ + a73 * k3_ + a74 * k4_ + a75 * k5_ + a76 * k6_);
    f(t_end, x_new_, k7_);
    n_evaluations_ += 6;

    x_stage_ = h * (e1 * k1_ + e3 * k3_ + e4 * k4_ + e5 * k5_ + e6 * k6_ + e7 * k7_);
    const double sum = (x_stage_.array() /
                        (atol_.array() + rtol_.array() * x_.array().abs().max(x_new_.array().abs())))
                           .square()
                           .sum();
    const double err = std::sqrt(sum / static_cast<double>(n_));
    if (!std::isfinite(err) || !x_new_.allFinite()) {
      return fail_nonfinite_(h, t_end);
    }

    if (err > 1.0) {
      // Rejected: shrink without the PI term ([HNW] p. 168; DOPRI5).
      ++n_rejected_;
      rejected = true;
      h *= std::max(settings_.factor_min, settings_.safety * std::pow(err, -alpha_));
      continue;  // the floor is checked at the top of the loop
    }

    // Accepted. pow(0, -alpha) = inf is clamped to factor_max.
    double factor = settings_.safety * std::pow(err, -alpha_);
    if (settings_.pi_beta > 0.0) {
      factor *= std::pow(err_old_, settings_.pi_beta);
    }
    factor = std::min(settings_.factor_max, std::max(settings_.factor_min, factor));
    double h_new = h * factor;
    if (rejected) {
      h_new = std::min(h_new, h);
    } else if (clipped) {
      h_new = std::max(h_new, h_planned);
    }
    err_old_ = std::max(err, kErrOldMin);

    // Dense-output coefficients (DOPRI5, before FSAL overwrites k1).
    x_prev_ = x_;
    r2_ = x_new_ - x_;
    r3_ = h * k1_ - r2_;
    r4_ = r2_ - h * k7_ - r3_;
    r5_ = h * (d1 * k1_ + d3 * k3_ + d4 * k4_ + d5 * k5_ + d6 * k6_ + d7 * k7_);

    x_ = x_new_;
    k1_ = k7_;  // FSAL
    t_prev_ = t0;
    t_ = t_end;
    h_last_ = h;
    h_next_ = std::min(h_new, settings_.h_max);
    ++n_accepted_;
    return StepStatus::ok;
  }
}

template <DerivativeFunction F>
AdvanceResult DormandPrince45::advance_to(F&& f, double t_end) {
  AdvanceResult r;
  if (!initialized_ || !(t_end >= t_)) {
    r.status = fail_(StepStatus::invalid_call, 0.0);
    r.t = t_;
    return r;
  }
  while (t_ < t_end) {
    const StepStatus s = step(f, t_end);
    if (s != StepStatus::ok) {
      r.status = s;
      break;
    }
    ++r.steps;
  }
  r.t = t_;
  return r;
}

}  // namespace uavdyn
