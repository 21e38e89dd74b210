// Integrators: RK4 convergence order on problems with analytic solutions; Dormand-Prince 5(4)
// accuracy (harmonic oscillator, Kepler orbit: energy, angular momentum, return after a period),
// step control, order of the dense output, exact end values, failure statuses, and no heap
// allocation in a step (tests/support/allocation_counter.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <iostream>
#include <limits>
#include <new>
#include <numbers>
#include <string>
#include <vector>

#include "uavdyn/core/error.hpp"
#include "uavdyn/sim/integrators.hpp"
#include "allocation_counter.hpp"

namespace uavdyn {
namespace {

// ---- tolerances ---------------------------------------------------------------------------------
// Measured order of a 4th-order method by halving h: 4 +- 0.2 covers the O(h) correction of the
// leading error term at the step sizes used (h <= 0.1 in units of the problem's time scale).
constexpr double kRk4OrderLow = 3.8;
constexpr double kRk4OrderHigh = 4.2;
// Local error of the order-4 dense output is O(h^5): measured exponent 5 +- 0.2, same reasoning.
constexpr double kDenseOrderLow = 4.8;
constexpr double kDenseOrderHigh = 5.2;
// Bit-for-bit: interpolate() returns the stored step values at the ends.
constexpr double kExact = 0.0;

// Harmonic oscillator, rtol = atol = 1e-9, 0..20 s (about 3 periods, ~300 steps): each step's
// local error is <= the tolerance (~1e-9 of a unit amplitude), and errors add along the orbit
// (neutrally stable), so the global error stays below steps x tol ~ 3e-7.
constexpr double kHarmonicRtol = 1e-9;
constexpr double kHarmonicTol = 3e-7;

// Kepler orbit e = 0.5 over one period at rtol = 1e-10, atol = 1e-12: a few hundred steps, each
// with a local error <= rtol x |x| (|x| <= 1.7); energy and angular momentum are not conserved by
// DP45 but drift by at most about the sum of the local errors, steps x rtol ~ 5e-8 relative; the
// position after one period adds the phase error from the energy error (dr ~ 3 pi dE/E ~ 10x),
// so 1e-6 absolute for a 0.5 periapsis radius.
constexpr double kKeplerRtol = 1e-10;
constexpr double kKeplerInvariantTol = 5e-8;
constexpr double kKeplerReturnTol = 1e-6;
// Dense output in the middle of the orbit (apoapsis at T/2): one interpolation with a local error
// O(h^5) of a step whose endpoint error is ~rtol, plus the accumulated global error.
constexpr double kKeplerApoapsisTol = 1e-6;

// Number of accepted steps scales as rtol^(-1/5) (local error ~ h^5): a factor 100 in rtol gives
// 100^(1/5) = 2.51 times the steps; +- 25 % for the start-up steps and integer counts.
constexpr double kStepRatioLow = 2.0;
constexpr double kStepRatioHigh = 3.2;

// Stiff-ish decay y' = -lambda (y - cos t) at rtol = 1e-6: the problem is contractive (errors
// decay at rate lambda), so the global error stays at the level of the per-step tolerance;
// 10 x rtol.
constexpr double kStiffTol = 1e-5;
// Real stability interval of the DP5 solution, about [-3.3, 0] in h lambda: steps limited by
// stability cannot exceed it (rounded up).
constexpr double kDp5RealStabilityBound = 3.4;

// Finite-time blow-up of y' = y^2 at t = 1: the numerical solution is a perturbed trajectory
// whose blow-up time differs from 1 by about the accumulated relative error (~ steps x rtol, a
// few hundred steps at rtol 1e-8: 500 x 1e-8 = 5e-6).
constexpr double kBlowUpTimeTol = 1e-5;

// Quaternion kinematics with renormalization after each step: |q| = 1 to a few ulps.
constexpr double kUnitNormTol = 4.0 * std::numeric_limits<double>::epsilon();
// Quaternion after 30 s at rtol 1e-6: ~50 steps, errors add along the rotation: 50 x 1e-6.
constexpr double kQuatTol = 5e-5;

// ---- test problems ------------------------------------------------------------------------------
StateVector make_state(std::initializer_list<double> v) {
  StateVector x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double e : v) {
    x[i++] = e;
  }
  return x;
}

const auto f_grow = [](double, const StateVector& x, StateVector& xd) { xd = x; };
const auto f_decay = [](double, const StateVector& x, StateVector& xd) { xd = -x; };
// x'' = -x as (x, v); exact from (1, 0): (cos t, -sin t).
const auto f_harmonic = [](double, const StateVector& x, StateVector& xd) {
  xd[0] = x[1];
  xd[1] = -x[0];
};
const auto f_cos = [](double t, const StateVector&, StateVector& xd) { xd[0] = std::cos(t); };
// Two-body problem with mu = 1: state (x, y, vx, vy).
const auto f_kepler = [](double, const StateVector& s, StateVector& sd) {
  const double r2 = s[0] * s[0] + s[1] * s[1];
  const double r3 = r2 * std::sqrt(r2);
  sd[0] = s[2];
  sd[1] = s[3];
  sd[2] = -s[0] / r3;
  sd[3] = -s[1] / r3;
};

double kepler_energy(const StateVector& s) {
  return 0.5 * (s[2] * s[2] + s[3] * s[3]) - 1.0 / std::hypot(s[0], s[1]);
}
double kepler_angular_momentum(const StateVector& s) { return s[0] * s[3] - s[1] * s[2]; }

// Periapsis state of an orbit with a = 1, mu = 1 and eccentricity e: r_p = 1 - e,
// v_p = sqrt((1 + e) / (1 - e)) (vis-viva); period 2 pi.
StateVector kepler_periapsis(double e) {
  return make_state({1.0 - e, 0.0, 0.0, std::sqrt((1.0 + e) / (1.0 - e))});
}

template <class F, class Exact>
double rk4_global_error(F f, const StateVector& x0, double t_end, int n_steps, Exact exact) {
  StateVector x = x0;
  Rk4Workspace ws;
  const double h = t_end / n_steps;
  double t = 0.0;
  for (int i = 0; i < n_steps; ++i) {
    EXPECT_EQ(rk4_step(f, t, x, h, ws), StepStatus::ok);
    t = (i + 1) * h;
  }
  return (x - exact(t_end)).norm();
}

template <class F, class Exact>
void expect_rk4_order_4(F f, const StateVector& x0, double t_end, int n0, Exact exact) {
  double e_prev = rk4_global_error(f, x0, t_end, n0, exact);
  for (int n = 2 * n0; n <= 8 * n0; n *= 2) {
    const double e = rk4_global_error(f, x0, t_end, n, exact);
    const double order = std::log2(e_prev / e);
    EXPECT_GT(order, kRk4OrderLow) << "n = " << n << ", errors " << e_prev << " -> " << e;
    EXPECT_LT(order, kRk4OrderHigh) << "n = " << n << ", errors " << e_prev << " -> " << e;
    e_prev = e;
  }
}

// ---- RK4 ----------------------------------------------------------------------------------------
TEST(Rk4, FourthOrderOnExponentialGrowth) {
  expect_rk4_order_4(f_grow, make_state({1.0}), 1.0, 10,
                     [](double t) { return make_state({std::exp(t)}); });
}

TEST(Rk4, FourthOrderOnExponentialDecay) {
  expect_rk4_order_4(f_decay, make_state({1.0}), 1.0, 10,
                     [](double t) { return make_state({std::exp(-t)}); });
}

TEST(Rk4, FourthOrderOnHarmonicOscillator) {
  expect_rk4_order_4(f_harmonic, make_state({1.0, 0.0}), 5.0, 50,
                     [](double t) { return make_state({std::cos(t), -std::sin(t)}); });
}

TEST(Rk4, NonFiniteCandidateLeavesStateUnchanged) {
  const auto f_nan = [](double t, const StateVector& x, StateVector& xd) {
    xd[0] = t > 0.05 ? std::numeric_limits<double>::quiet_NaN() : x[0];
  };
  StateVector x = make_state({1.0});
  Rk4Workspace ws;
  double t = 0.0;
  EXPECT_EQ(rk4_step(f_nan, t, x, 0.1, ws), StepStatus::nonfinite);
  EXPECT_EQ(t, 0.0);
  EXPECT_EQ(x[0], 1.0);
}

TEST(Rk4, AllFiniteAgreesWithEigenOnEveryKindOfEntry) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double big = std::numeric_limits<double>::max();
  const double tiny = std::numeric_limits<double>::denorm_min();
  const std::vector<std::vector<double>> cases = {
      {},         {1.0},       {-0.0, 0.0}, {big, big, -big, big},     {tiny, -tiny},
      {1.0, inf}, {-inf, 2.0}, {nan},       {1.0, 2.0, 3.0, nan, 5.0}, {big, -big, inf},
      {inf, -inf}};
  for (const std::vector<double>& v : cases) {
    StateVector x(static_cast<Eigen::Index>(v.size()));
    for (size_t i = 0; i < v.size(); ++i) {
      x[static_cast<Eigen::Index>(i)] = v[i];
    }
    EXPECT_EQ(all_finite(x), x.allFinite()) << v.size();
  }
  // Every position of a single bad entry in a full-length vector.
  for (int i = 0; i < kMaxStates; ++i) {
    StateVector x = StateVector::Constant(kMaxStates, 1e300);
    EXPECT_TRUE(all_finite(x));
    x[i] = i % 2 == 0 ? nan : -inf;
    EXPECT_FALSE(all_finite(x)) << i;
  }
}

// ---- Dormand-Prince: accuracy -------------------------------------------------------------------
DormandPrince45Settings tolerances(double rtol, double atol) {
  DormandPrince45Settings s;
  s.rtol = rtol;
  s.atol = atol;
  return s;
}

TEST(DormandPrince45, HarmonicOscillatorAccuracy) {
  DormandPrince45 dp(tolerances(kHarmonicRtol, kHarmonicRtol));
  ASSERT_EQ(dp.init(f_harmonic, 0.0, make_state({1.0, 0.0})), StepStatus::ok);
  const double t_end = 20.0;
  const AdvanceResult r = dp.advance_to(f_harmonic, t_end);
  ASSERT_EQ(r.status, StepStatus::ok);
  EXPECT_EQ(r.t, t_end);  // lands on t_end bit for bit
  EXPECT_EQ(dp.t(), t_end);
  EXPECT_EQ(r.steps, dp.accepted_steps());
  EXPECT_NEAR(dp.x()[0], std::cos(t_end), kHarmonicTol);
  EXPECT_NEAR(dp.x()[1], -std::sin(t_end), kHarmonicTol);
  // Automatic first step costs 2 evaluations (k1 and the Euler probe), then 6 per attempt (FSAL).
  EXPECT_EQ(dp.evaluations(), 2 + 6 * (dp.accepted_steps() + dp.rejected_steps()));
}

struct KeplerRun {
  StateVector x0, x_end, x_apo;
  long steps = 0;
};

KeplerRun run_kepler(const DormandPrince45Settings& s, double e) {
  KeplerRun run;
  run.x0 = kepler_periapsis(e);
  const double period = 2.0 * std::numbers::pi;
  DormandPrince45 dp(s);
  EXPECT_EQ(dp.init(f_kepler, 0.0, run.x0), StepStatus::ok);
  bool have_apo = false;
  while (dp.t() < period) {
    EXPECT_EQ(dp.step(f_kepler, period), StepStatus::ok);
    if (!have_apo && dp.t() >= 0.5 * period) {
      EXPECT_TRUE(dp.interpolate(0.5 * period, run.x_apo));
      have_apo = true;
    }
  }
  EXPECT_EQ(dp.t(), period);
  run.x_end = dp.x();
  run.steps = dp.accepted_steps();
  return run;
}

TEST(DormandPrince45, KeplerOrbitConservesInvariantsAndCloses) {
  const double e = 0.5;
  for (const double beta : {0.0, 0.04}) {  // standard controller and DOPRI5's PI control
    DormandPrince45Settings s = tolerances(kKeplerRtol, 1e-12);
    s.pi_beta = beta;
    const KeplerRun run = run_kepler(s, e);
    const double E0 = kepler_energy(run.x0), L0 = kepler_angular_momentum(run.x0);
    EXPECT_NEAR(E0, -0.5, 1e-15);                     // -mu / (2a)
    EXPECT_NEAR(L0, std::sqrt(1.0 - e * e), 1e-15);  // sqrt(mu a (1 - e^2))
    const double dE = std::abs(kepler_energy(run.x_end) - E0) / std::abs(E0);
    const double dL = std::abs(kepler_angular_momentum(run.x_end) - L0) / std::abs(L0);
    const double dx = (run.x_end - run.x0).norm();
    EXPECT_LT(dE, kKeplerInvariantTol) << "beta " << beta;
    EXPECT_LT(dL, kKeplerInvariantTol) << "beta " << beta;
    EXPECT_LT(dx, kKeplerReturnTol) << "beta " << beta;
    // Apoapsis at half a period: r_a = a (1 + e) on the -x axis, speed sqrt((1 - e) / (1 + e)).
    const StateVector apo = make_state({-(1.0 + e), 0.0, 0.0, -std::sqrt((1.0 - e) / (1.0 + e))});
    EXPECT_LT((run.x_apo - apo).norm(), kKeplerApoapsisTol) << "beta " << beta;
    std::cout << "[ info ] Kepler e = 0.5, rtol = " << kKeplerRtol << ", beta = " << beta << ": "
              << run.steps << " steps, |dE/E| = " << dE << ", |dL/L| = " << dL
              << ", |x(T) - x0| = " << dx << ", apoapsis error " << (run.x_apo - apo).norm()
              << "\n";
  }
}

// ---- Dormand-Prince: step control ---------------------------------------------------------------
TEST(DormandPrince45, TighterToleranceTakesMoreStepsAtTheFifthRootRate) {
  long prev = 0;
  for (const double rtol : {1e-4, 1e-6, 1e-8, 1e-10}) {
    const KeplerRun run = run_kepler(tolerances(rtol, rtol * 1e-2), 0.5);
    if (prev > 0) {
      const double ratio = static_cast<double>(run.steps) / static_cast<double>(prev);
      EXPECT_GT(ratio, kStepRatioLow) << "rtol " << rtol;
      EXPECT_LT(ratio, kStepRatioHigh) << "rtol " << rtol;
    }
    prev = run.steps;
  }
}

TEST(DormandPrince45, StiffTransientCausesRejectionsAndStaysAccurate) {
  const double lambda = 200.0;
  const auto f = [lambda](double t, const StateVector& x, StateVector& xd) {
    xd[0] = -lambda * (x[0] - std::cos(t));
  };
  // y(t) = lambda (lambda cos t + sin t) / (lambda^2 + 1) + (y0 - lambda^2 / (lambda^2 + 1)) e^-lt
  const double l2 = lambda * lambda;
  const auto exact = [&](double t) {
    return lambda * (lambda * std::cos(t) + std::sin(t)) / (l2 + 1.0) -
           l2 / (l2 + 1.0) * std::exp(-lambda * t);
  };
  DormandPrince45 dp(tolerances(1e-6, 1e-8));
  ASSERT_EQ(dp.init(f, 0.0, make_state({0.0})), StepStatus::ok);
  double h_transient = 0.0;  // a step inside the transient (t < 1 ms, e^-lambda t > 0.8)
  double h_slow_max = 0.0;   // largest step on the slow manifold (not the shortened last one)
  while (dp.t() < 10.0) {
    ASSERT_EQ(dp.step(f, 10.0), StepStatus::ok);
    if (dp.t() < 1e-3) {
      h_transient = dp.h_last();
    } else if (dp.t() > 1.0 && dp.t() < 9.9) {
      h_slow_max = std::max(h_slow_max, dp.h_last());
    }
    EXPECT_NEAR(dp.x()[0], exact(dp.t()), kStiffTol) << "t = " << dp.t();
  }
  EXPECT_GT(dp.rejected_steps(), 0);
  // The transient needs small steps; on the slow manifold stability, not accuracy, bounds h.
  EXPECT_GT(h_transient, 0.0);
  EXPECT_LT(10.0 * h_transient, h_slow_max);
  EXPECT_LT(h_slow_max * lambda, kDp5RealStabilityBound);
}

// ---- Dormand-Prince: dense output ---------------------------------------------------------------
// One step of size h from t0 (accepted whatever the error: loose tolerance, h fixed by h_initial
// and h_max), then the largest interpolation error over several theta.
template <class F, class Exact>
double dense_error(F f, double t0, const StateVector& x0, double h, Exact exact) {
  DormandPrince45Settings s = tolerances(1.0, 1.0);
  s.h_initial = h;
  s.h_max = h;
  DormandPrince45 dp(s);
  EXPECT_EQ(dp.init(f, t0, x0), StepStatus::ok);
  EXPECT_EQ(dp.step(f, t0 + 10.0), StepStatus::ok);
  EXPECT_EQ(dp.h_last(), h);
  EXPECT_EQ(dp.rejected_steps(), 0);
  double worst = 0.0;
  StateVector out;
  for (const double theta : {0.1, 0.25, 0.4, 0.5, 0.6, 0.75, 0.9}) {
    const double t = t0 + theta * h;
    EXPECT_TRUE(dp.interpolate(t, out));
    worst = std::max(worst, (out - exact(t)).norm());
  }
  return worst;
}

template <class F, class Exact>
void expect_dense_local_order_5(F f, double t0, const StateVector& x0, Exact exact) {
  double e_prev = dense_error(f, t0, x0, 0.2, exact);
  for (double h = 0.1; h > 0.02; h *= 0.5) {
    const double e = dense_error(f, t0, x0, h, exact);
    const double order = std::log2(e_prev / e);
    EXPECT_GT(order, kDenseOrderLow) << "h = " << h << ", errors " << e_prev << " -> " << e;
    EXPECT_LT(order, kDenseOrderHigh) << "h = " << h << ", errors " << e_prev << " -> " << e;
    e_prev = e;
  }
}

TEST(DormandPrince45, DenseOutputIsFourthOrderOnQuadrature) {
  const double t0 = 0.3;
  expect_dense_local_order_5(f_cos, t0, make_state({2.0}), [t0](double t) {
    return make_state({2.0 + std::sin(t) - std::sin(t0)});
  });
}

TEST(DormandPrince45, DenseOutputIsFourthOrderOnDecay) {
  expect_dense_local_order_5(f_decay, 0.0, make_state({1.0}),
                             [](double t) { return make_state({std::exp(-t)}); });
}

TEST(DormandPrince45, DenseOutputIsFourthOrderOnHarmonicOscillator) {
  const double t0 = 1.0;
  expect_dense_local_order_5(f_harmonic, t0, make_state({std::cos(t0), -std::sin(t0)}),
                             [](double t) { return make_state({std::cos(t), -std::sin(t)}); });
}

TEST(DormandPrince45, DenseOutputAtStepEndsIsTheStepValues) {
  DormandPrince45 dp(tolerances(1e-7, 1e-9));
  ASSERT_EQ(dp.init(f_kepler, 0.0, kepler_periapsis(0.5)), StepStatus::ok);
  StateVector out;
  EXPECT_TRUE(dp.interpolate(0.0, out));  // before any step: only t0
  EXPECT_EQ((out - dp.x()).cwiseAbs().maxCoeff(), kExact);
  EXPECT_FALSE(dp.interpolate(0.1, out));
  for (int i = 0; i < 20; ++i) {
    const StateVector x_before = dp.x();
    const double t_before = dp.t();
    ASSERT_EQ(dp.step(f_kepler, 10.0), StepStatus::ok);
    EXPECT_EQ(dp.t_prev(), t_before);
    ASSERT_TRUE(dp.interpolate(dp.t_prev(), out));
    EXPECT_EQ((out - x_before).cwiseAbs().maxCoeff(), kExact);
    ASSERT_TRUE(dp.interpolate(dp.t(), out));
    EXPECT_EQ((out - dp.x()).cwiseAbs().maxCoeff(), kExact);
    // Continuity at the ends of the polynomial: theta = 1 - 1e-12 is within ~1e-12 |dx| of x.
    ASSERT_TRUE(dp.interpolate(dp.t() - 1e-12 * dp.h_last(), out));
    EXPECT_LT((out - dp.x()).norm(), 1e-10);
    EXPECT_FALSE(dp.interpolate(dp.t() + dp.h_last() * 1e-3, out));
    EXPECT_FALSE(dp.interpolate(dp.t_prev() - dp.h_last() * 1e-3, out));
  }
}

TEST(DormandPrince45, ShortenedStepLandsOnLimitAndKeepsThePlannedStep) {
  DormandPrince45 dp(tolerances(1e-8, 1e-10));
  ASSERT_EQ(dp.init(f_harmonic, 0.0, make_state({1.0, 0.0})), StepStatus::ok);
  ASSERT_EQ(dp.advance_to(f_harmonic, 1.0).status, StepStatus::ok);
  const double h_planned = dp.h_next();
  const double t_out = dp.t() + 0.01 * h_planned;  // an output time just ahead
  ASSERT_EQ(dp.step(f_harmonic, t_out), StepStatus::ok);
  EXPECT_EQ(dp.t(), t_out);
  EXPECT_GE(dp.h_next(), h_planned);  // the sliver does not collapse the step size
}

// ---- Dormand-Prince: failures -------------------------------------------------------------------
TEST(DormandPrince45, FiniteTimeBlowUpReportsStepTooSmall) {
  const auto f = [](double, const StateVector& x, StateVector& xd) { xd[0] = x[0] * x[0]; };
  DormandPrince45 dp(tolerances(1e-8, 1e-10));
  ASSERT_EQ(dp.init(f, 0.0, make_state({1.0})), StepStatus::ok);
  StepStatus status = StepStatus::ok;
  constexpr int kMaxSteps = 100000;  // far more than needed; guards against a hang
  int steps = 0;
  for (; steps < kMaxSteps && status == StepStatus::ok; ++steps) {
    status = dp.step(f, 2.0);
  }
  EXPECT_LT(steps, kMaxSteps);
  EXPECT_EQ(status, StepStatus::step_too_small);
  EXPECT_EQ(dp.last_failure().status, StepStatus::step_too_small);
  EXPECT_EQ(dp.last_failure().t, dp.t());
  EXPECT_NEAR(dp.t(), 1.0, kBlowUpTimeTol);
  EXPECT_TRUE(std::isfinite(dp.x()[0]));
  EXPECT_GT(dp.x()[0], 1e8);  // y = 1 / (1 - t) near the singularity
  std::cout << "[ info ] y' = y^2: step_too_small at t = " << dp.t() << " (1 - t = " << 1.0 - dp.t()
            << ") after " << dp.accepted_steps() << " steps, y = " << dp.x()[0] << "\n";
}

TEST(DormandPrince45, MinimumStepSettingIsReported) {
  const auto f = [](double, const StateVector& x, StateVector& xd) { xd[0] = x[0] * x[0]; };
  DormandPrince45Settings s = tolerances(1e-8, 1e-10);
  s.h_min = 1e-4;
  DormandPrince45 dp(s);
  ASSERT_EQ(dp.init(f, 0.0, make_state({1.0})), StepStatus::ok);
  StepStatus status = StepStatus::ok;
  for (int i = 0; i < 100000 && status == StepStatus::ok; ++i) {
    status = dp.step(f, 2.0);
  }
  EXPECT_EQ(status, StepStatus::step_too_small);
  EXPECT_LT(dp.last_failure().h, s.h_min);
  EXPECT_LT(dp.t(), 1.0);
}

TEST(DormandPrince45, NanFromDerivativeIsReported) {
  // f is NaN after t = 0.5 (sqrt of a negative number).
  const auto f = [](double t, const StateVector& x, StateVector& xd) {
    xd[0] = std::sqrt(0.5 - t);
    xd[1] = x[0];
  };
  DormandPrince45 dp(tolerances(1e-6, 1e-8));
  ASSERT_EQ(dp.init(f, 0.0, make_state({0.0, 0.0})), StepStatus::ok);
  StepStatus status = StepStatus::ok;
  StateVector x_last = dp.x();
  double t_last = dp.t();
  for (int i = 0; i < 10000 && status == StepStatus::ok; ++i) {
    x_last = dp.x();
    t_last = dp.t();
    status = dp.step(f, 1.0);
  }
  ASSERT_EQ(status, StepStatus::nonfinite);
  EXPECT_STREQ(to_string(status), "nonfinite");
  const StepFailure& fail = dp.last_failure();
  EXPECT_EQ(fail.status, StepStatus::nonfinite);
  EXPECT_EQ(fail.component, 0);
  EXPECT_GT(fail.t_eval, 0.5);
  EXPECT_EQ(fail.t, t_last);
  // The state stays at the last accepted step.
  EXPECT_EQ(dp.t(), t_last);
  EXPECT_LE(dp.t(), 0.5);
  EXPECT_EQ((dp.x() - x_last).cwiseAbs().maxCoeff(), kExact);
}

TEST(DormandPrince45, NanAtInitialStateIsReported) {
  const auto f = [](double, const StateVector&, StateVector& xd) {
    xd[0] = 1.0;
    xd[1] = std::numeric_limits<double>::quiet_NaN();
  };
  DormandPrince45 dp(tolerances(1e-6, 1e-8));
  EXPECT_EQ(dp.init(f, 0.0, make_state({0.0, 0.0})), StepStatus::nonfinite);
  EXPECT_EQ(dp.last_failure().component, 1);
  EXPECT_EQ(dp.last_failure().t_eval, 0.0);
  EXPECT_EQ(dp.step(f, 1.0), StepStatus::invalid_call);  // not initialized
}

TEST(DormandPrince45, InvalidCalls) {
  DormandPrince45 dp(tolerances(1e-6, 1e-8));
  EXPECT_EQ(dp.step(f_decay, 1.0), StepStatus::invalid_call);  // before init
  ASSERT_EQ(dp.init(f_decay, 2.0, make_state({1.0})), StepStatus::ok);
  EXPECT_EQ(dp.step(f_decay, 2.0), StepStatus::invalid_call);  // t_limit == t
  EXPECT_EQ(dp.step(f_decay, 1.0), StepStatus::invalid_call);  // backwards
  EXPECT_EQ(dp.advance_to(f_decay, 1.0).status, StepStatus::invalid_call);
  const AdvanceResult r = dp.advance_to(f_decay, 2.0);  // already there
  EXPECT_EQ(r.status, StepStatus::ok);
  EXPECT_EQ(r.steps, 0);
}

// ---- settings -----------------------------------------------------------------------------------
std::string config_error_message(const DormandPrince45Settings& s) {
  try {
    DormandPrince45 dp(s);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(DormandPrince45Settings, ValidationMessagesNameFieldValueAndRule) {
  DormandPrince45Settings s;
  s.rtol = -1.0;
  EXPECT_EQ(config_error_message(s), "DormandPrince45Settings.rtol = -1: must be finite and >= 0");
  s = DormandPrince45Settings{};
  s.atol = 0.0;
  EXPECT_EQ(config_error_message(s), "DormandPrince45Settings.atol = 0: must be finite and > 0");
  s = DormandPrince45Settings{};
  s.atol = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(config_error_message(s), "DormandPrince45Settings.atol = nan: must be finite and > 0");
  s = DormandPrince45Settings{};
  s.h_min = 2.0;
  s.h_max = 1.0;
  EXPECT_EQ(config_error_message(s),
            "DormandPrince45Settings.h_min = 2: must be finite, >= 0 and <= h_max");
  s = DormandPrince45Settings{};
  s.h_max = 0.0;
  EXPECT_EQ(config_error_message(s),
            "DormandPrince45Settings.h_max = 0: must be > 0 (infinity = no limit)");
  s = DormandPrince45Settings{};
  s.safety = 1.0;
  EXPECT_EQ(config_error_message(s), "DormandPrince45Settings.safety = 1: must be in (0, 1)");
  s = DormandPrince45Settings{};
  s.factor_max = 0.5;
  EXPECT_EQ(config_error_message(s),
            "DormandPrince45Settings.factor_max = 0.5: must be finite and >= 1");
  s = DormandPrince45Settings{};
  s.pi_beta = 0.3;
  EXPECT_EQ(config_error_message(s), "DormandPrince45Settings.pi_beta = 0.29999999999999999: "
                                     "must be in [0, 0.2)");
  s = DormandPrince45Settings{};
  s.atol_per_component = make_state({1e-9, -1.0});
  EXPECT_EQ(config_error_message(s),
            "DormandPrince45Settings.atol_per_component[1] = -1: must be finite and > 0");
  EXPECT_EQ(config_error_message(DormandPrince45Settings{}), "");
}

TEST(DormandPrince45Settings, PerComponentToleranceSizeIsCheckedAtInit) {
  DormandPrince45Settings s;
  s.atol_per_component = make_state({1e-9, 1e-9, 1e-9});
  DormandPrince45 dp(s);
  EXPECT_THROW(dp.init(f_harmonic, 0.0, make_state({1.0, 0.0})), ConfigError);
}

TEST(DormandPrince45Settings, PerComponentEqualToScalarGivesIdenticalSteps) {
  DormandPrince45Settings scalar = tolerances(1e-7, 1e-9);
  DormandPrince45Settings vec = scalar;
  vec.rtol_per_component = StateVector::Constant(4, 1e-7);
  vec.atol_per_component = StateVector::Constant(4, 1e-9);
  DormandPrince45 a(scalar), b(vec);
  ASSERT_EQ(a.init(f_kepler, 0.0, kepler_periapsis(0.5)), StepStatus::ok);
  ASSERT_EQ(b.init(f_kepler, 0.0, kepler_periapsis(0.5)), StepStatus::ok);
  ASSERT_EQ(a.advance_to(f_kepler, 3.0).status, StepStatus::ok);
  ASSERT_EQ(b.advance_to(f_kepler, 3.0).status, StepStatus::ok);
  EXPECT_EQ(a.accepted_steps(), b.accepted_steps());
  EXPECT_EQ((a.x() - b.x()).cwiseAbs().maxCoeff(), kExact);
}

TEST(DormandPrince45Settings, LooseToleranceOnOneComponentTakesFewerSteps) {
  // The (x, y) position tolerance dominates: loosening it alone must reduce the step count.
  DormandPrince45Settings tight = tolerances(1e-9, 1e-11);
  DormandPrince45Settings loose = tight;
  loose.rtol_per_component = make_state({1e-5, 1e-5, 1e-9, 1e-9});
  loose.atol_per_component = make_state({1e-7, 1e-7, 1e-11, 1e-11});
  const long n_tight = run_kepler(tight, 0.5).steps;
  const long n_loose = run_kepler(loose, 0.5).steps;
  EXPECT_LT(n_loose, n_tight);
  EXPECT_GT(n_loose, 0);
}

// ---- quaternion projection by the caller --------------------------------------------------------
TEST(DormandPrince45, CallerRenormalizesQuaternionAfterEachStep) {
  // q' = 1/2 q (x) (0, w) with constant body rate w = (0.3, -0.2, 0.5) rad/s; exact: rotation
  // about w by |w| t. State (qw, qx, qy, qz), scalar first.
  const double wx = 0.3, wy = -0.2, wz = 0.5;
  const auto f = [=](double, const StateVector& q, StateVector& qd) {
    qd[0] = 0.5 * (-q[1] * wx - q[2] * wy - q[3] * wz);
    qd[1] = 0.5 * (q[0] * wx + q[2] * wz - q[3] * wy);
    qd[2] = 0.5 * (q[0] * wy - q[1] * wz + q[3] * wx);
    qd[3] = 0.5 * (q[0] * wz + q[1] * wy - q[2] * wx);
  };
  DormandPrince45 dp(tolerances(1e-6, 1e-8));
  ASSERT_EQ(dp.init(f, 0.0, make_state({1.0, 0.0, 0.0, 0.0})), StepStatus::ok);
  const auto renormalize = [](StateVector& x) { x.head<4>() /= x.head<4>().norm(); };
  while (dp.t() < 30.0) {
    ASSERT_EQ(dp.step(f, 30.0), StepStatus::ok);
    dp.project(renormalize);
    EXPECT_NEAR(dp.x().head<4>().norm(), 1.0, kUnitNormTol);
  }
  const double w = std::sqrt(wx * wx + wy * wy + wz * wz);
  const double half = 0.5 * w * 30.0;
  const StateVector q_exact = make_state({std::cos(half), std::sin(half) * wx / w,
                                          std::sin(half) * wy / w, std::sin(half) * wz / w});
  EXPECT_LT((dp.x() - q_exact).norm(), kQuatTol);
}

// ---- no heap allocation in a step ---------------------------------------------------------------
struct Linear13 {
  Eigen::Matrix<double, 13, 13> A;
  Linear13() {
    A.setZero();
    for (int i = 0; i < 6; ++i) {  // six rotations at 1..6 rad/s and one slow decay
      A(2 * i, 2 * i + 1) = i + 1.0;
      A(2 * i + 1, 2 * i) = -(i + 1.0);
    }
    A(12, 12) = -0.1;
  }
  void operator()(double, const StateVector& x, StateVector& xd) const { xd.noalias() = A * x; }
};

TEST(Allocation, Rk4AndDormandPrinceStepsDoNotAllocate) {
  const Linear13 f;
  StateVector x = StateVector::Ones(13);
  ASSERT_EQ(x.size(), 13);
  Rk4Workspace ws;
  double t = 0.0;
  DormandPrince45 dp(tolerances(1e-8, 1e-10));
  ASSERT_EQ(dp.init(f, 0.0, x), StepStatus::ok);
  StateVector out;
  // Warm-up outside the counted region (first use of any lazily initialized runtime facility).
  ASSERT_EQ(rk4_step(f, t, x, 0.01, ws), StepStatus::ok);
  ASSERT_EQ(dp.step(f, 100.0), StepStatus::ok);

  test::start_counting_allocations();
  const StepStatus s_rk4 = rk4_step(f, t, x, 0.01, ws);
  const long n_rk4 = test::stop_counting_allocations();
  test::start_counting_allocations();
  const StepStatus s_dp = dp.step(f, 100.0);
  const bool ok_interp = dp.interpolate(0.5 * (dp.t_prev() + dp.t()), out);
  const long n_dp = test::stop_counting_allocations();

  // Sanity check that the counter works: a std::vector allocates.
  test::start_counting_allocations();
  std::vector<double>* v = new std::vector<double>(100);
  const long n_vector = test::stop_counting_allocations();
  delete v;
  EXPECT_GE(n_vector, 1);  // the buffer at least (the compiler may elide the new-expression itself)

  EXPECT_EQ(s_rk4, StepStatus::ok);
  EXPECT_EQ(s_dp, StepStatus::ok);
  EXPECT_TRUE(ok_interp);
  EXPECT_EQ(n_rk4, 0);
  EXPECT_EQ(n_dp, 0);
}

}  // namespace
}  // namespace uavdyn
