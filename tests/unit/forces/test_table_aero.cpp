// TableAero (include/uavdyn/forces/table_aero.hpp): tables sampled from the Beard & McLain
// derivative model reproduce it exactly at the grid points and within the linear-interpolation
// error bound between them (computed here from the grid spacing and the second derivative of the
// book's lift formula); the linear parts are reproduced to rounding; wind-axes tables agree with
// ConstantAero; Mach and flap tables read the right inputs; clamping; no allocation; every
// validation message.
#include <gtest/gtest.h>

#include "flight_condition_builder.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/forces/beard_mclain_aero.hpp"
#include "uavdyn/forces/constant_aero.hpp"
#include "uavdyn/forces/table_aero.hpp"

namespace uavdyn {
namespace {

// Rounding of a coefficient: sums of <= 10 terms of magnitude <= ~10 (the 3-D blend, the damping
// terms); 1e-13 is ~50 ulps of 10.
constexpr double kCoefficientRoundingTol = 1e-13;

const StateVector kNoState = StateVector::Zero(13);

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no ConfigError)";
}

using test::make_flight_condition;

std::vector<double> degrees(int from, int to, int step) {
  std::vector<double> v;
  for (int d = from; d <= to; d += step) v.push_back(d * kRadPerDeg);
  return v;
}

// The grid of the sampled model: alpha -30..45 deg every 1 deg (0 is a breakpoint: the flat-plate
// term has a kink in its second derivative there), beta -20..20 every 5, elevator -25..25 every 5;
// aileron and rudder -20..20 every 5.
struct Grid {
  std::vector<double> alpha = degrees(-30, 45, 1);
  std::vector<double> beta = degrees(-20, 20, 5);
  std::vector<double> elevator = degrees(-25, 25, 5);
  std::vector<double> aileron = degrees(-20, 20, 5);
  std::vector<double> rudder = degrees(-20, 20, 5);
};

/// Tables sampled from the B&M model: all six coefficients on the (alpha, beta, elevator) grid at
/// zero rates and zero aileron and rudder, plus (aileron, rudder) increments for C_Y, C_ell, C_n; the
/// rate derivatives copied as damping terms; forces in stability axes as in B&M.
TableAeroParams tables_from(const BeardMcLainAero& bm, const Grid& g) {
  TableAeroParams t;
  t.force_axes = AeroForceAxes::stability;
  const auto three_d = [&](double AeroCoefficients::*k) {
    AeroTableParams p;
    p.variables = {AeroVariable::alpha, AeroVariable::beta, AeroVariable::elevator};
    p.table.breakpoints = {g.alpha, g.beta, g.elevator};
    for (double a : g.alpha)
      for (double b : g.beta)
        for (double e : g.elevator)
          p.table.values.push_back(bm.calc_coefficients(make_flight_condition(25.0, a, b, Vec3::Zero(), e, 0, 0)).*k);
    return p;
  };
  const auto controls = [&](double AeroCoefficients::*k) {
    AeroTableParams p;
    p.variables = {AeroVariable::aileron, AeroVariable::rudder};
    p.table.breakpoints = {g.aileron, g.rudder};
    const double at_zero = bm.calc_coefficients(make_flight_condition(25.0, 0, 0, Vec3::Zero(), 0, 0, 0)).*k;
    for (double da : g.aileron)
      for (double dr : g.rudder)
        p.table.values.push_back(bm.calc_coefficients(make_flight_condition(25.0, 0, 0, Vec3::Zero(), 0, da, dr)).*k - at_zero);
    return p;
  };
  t.C_D = {three_d(&AeroCoefficients::C_D)};
  t.C_L = {three_d(&AeroCoefficients::C_L)};
  t.C_m = {three_d(&AeroCoefficients::C_m)};
  t.C_Y = {three_d(&AeroCoefficients::C_Y), controls(&AeroCoefficients::C_Y)};
  t.C_ell = {three_d(&AeroCoefficients::C_ell), controls(&AeroCoefficients::C_ell)};
  t.C_n = {three_d(&AeroCoefficients::C_n), controls(&AeroCoefficients::C_n)};
  const BeardMcLainAeroParams& p = bm.params();
  t.C_D_q = p.C_D_q, t.C_L_q = p.C_L_q, t.C_m_q = p.C_m_q;
  t.C_Y_p = p.C_Y_p, t.C_Y_r = p.C_Y_r, t.C_ell_p = p.C_ell_p, t.C_ell_r = p.C_ell_r, t.C_n_p = p.C_n_p,
  t.C_n_r = p.C_n_r;
  t.damping_min_airspeed = p.damping_min_airspeed;
  return t;
}

/// Second derivative of the book's C_L(alpha) (eqs. 4.9-4.10), written out here: with
/// sigma = 1 - s1 s2, s1 = s(M (a0 - a)), s2 = s(M (a0 + a)), s the logistic,
/// C_L = lin + sigma (fp - lin), lin = C_L_0 + C_L_alpha a, fp = 2 sign(a) sin^2 a cos a:
/// C_L'' = sigma'' (fp - lin) + 2 sigma' (fp' - C_L_alpha) + sigma fp''.
double book_CL_second_derivative(double a, const BeardMcLainAeroParams& p) {
  const double M = p.M;
  const double s1 = 1.0 / (1.0 + std::exp(-M * (p.alpha0 - a))), s2 = 1.0 / (1.0 + std::exp(-M * (p.alpha0 + a)));
  const double s1d = -M * s1 * (1 - s1), s2d = M * s2 * (1 - s2);
  const double s1dd = M * M * s1 * (1 - s1) * (1 - 2 * s1), s2dd = M * M * s2 * (1 - s2) * (1 - 2 * s2);
  const double sigma = 1 - s1 * s2, sigma_d = -(s1d * s2 + s1 * s2d),
               sigma_dd = -(s1dd * s2 + 2 * s1d * s2d + s1 * s2dd);
  const double sg = a >= 0 ? 1.0 : -1.0, sa = std::sin(a), ca = std::cos(a);
  const double fp = 2 * sg * sa * sa * ca, fp_d = 2 * sg * (2 * sa * ca * ca - sa * sa * sa),
               fp_dd = 2 * sg * (2 * ca * ca * ca - 7 * sa * sa * ca);
  const double lin = p.C_L_0 + p.C_L_alpha * a;
  return sigma_dd * (fp - lin) + 2 * sigma_d * (fp_d - p.C_L_alpha) + sigma * fp_dd;
}

/// Bound of |C_L''| on [a0, a1]: the largest sampled |C_L''| plus the largest change between
/// neighbouring samples (which bounds what the sampling can miss between them).
double second_derivative_bound(double a0, double a1, const BeardMcLainAeroParams& p) {
  constexpr int kSamples = 2000;
  double worst = 0.0, jump = 0.0, prev = 0.0;
  for (int i = 0; i <= kSamples; ++i) {
    // At a = 0, where the flat-plate term's second derivative jumps, a cell ending there takes
    // the left limit (book_CL_second_derivative(0) is the right one).
    const double a = (i == kSamples && a1 == 0.0) ? -1e-300 : a0 + (a1 - a0) * i / kSamples;
    const double f2 = book_CL_second_derivative(a, p);
    worst = std::max(worst, std::abs(f2));
    if (i > 0) jump = std::max(jump, std::abs(f2 - prev));
    prev = f2;
  }
  return worst + jump;
}

TEST(TableAero, BookSecondDerivativeOfTheLiftIsRight) {
  // Check of the test's own C_L'' against central differences of the library's C_L.
  const BeardMcLainAero bm(aerosonde_mavsim2020(), aerosonde_geometry());
  for (double a : {-0.6, -0.47, -0.3, 0.05, 0.3, 0.42, 0.47, 0.55, 0.7}) {
    const double h = 1e-4;
    const double fd = (bm.calc_CL_alpha(a + h) - 2 * bm.calc_CL_alpha(a) + bm.calc_CL_alpha(a - h)) / (h * h);
    const double exact = book_CL_second_derivative(a, bm.params());
    // truncation h^2/12 |C_L''''| with |C_L''''| ~ M^4 / 8 ~ 8e5: ~1e-3 ; rounding 4 eps / h^2 ~ 1e-7
    EXPECT_NEAR(fd, exact, 2e-3 + 1e-6 * std::abs(exact)) << a;
  }
}

class TableFromBeardMcLain : public ::testing::Test {
 protected:
  BeardMcLainAero bm_{aerosonde_mavsim2020(), aerosonde_geometry()};
  Grid grid_;
  TableAero table_{tables_from(bm_, grid_), aerosonde_geometry()};
};

TEST_F(TableFromBeardMcLain, ExactAtTheGridPoints) {
  // Zero rates, zero aileron and rudder (where the increment tables are exactly 0): the table
  // returns the sampled values bit for bit, and the wrench follows from the same coefficients
  // through the same rotation.
  for (std::size_t i = 0; i < grid_.alpha.size(); i += 3) {
    for (double b : grid_.beta) {
      for (double e : grid_.elevator) {
        const FlightCondition fc = make_flight_condition(25.0, grid_.alpha[i], b, Vec3::Zero(), e, 0.0, 0.0);
        const AeroCoefficients kt = table_.calc_coefficients(fc), kb = bm_.calc_coefficients(fc);
        ASSERT_EQ(kt.C_D, kb.C_D);
        ASSERT_EQ(kt.C_Y, kb.C_Y);
        ASSERT_EQ(kt.C_L, kb.C_L);
        ASSERT_EQ(kt.C_ell, kb.C_ell);
        ASSERT_EQ(kt.C_m, kb.C_m);
        ASSERT_EQ(kt.C_n, kb.C_n);
        const Wrench wt = table_.calc_wrench(fc, Controls{}, kNoState), wb = bm_.calc_wrench(fc, Controls{}, kNoState);
        ASSERT_EQ(wt.F_B, wb.F_B);
        ASSERT_EQ(wt.M_B, wb.M_B);
      }
    }
  }
}

TEST_F(TableFromBeardMcLain, WithinTheInterpolationErrorBoundBetweenGridPoints) {
  const BeardMcLainAeroParams& p = bm_.params();
  const ReferenceGeometry geo = aerosonde_geometry();
  const double k_induced = 1.0 / (kPi * p.e * geo.span * geo.span / geo.area);
  std::mt19937_64 rng(2024);
  const auto uniform = [&](const std::vector<double>& v) {
    return std::uniform_real_distribution<double>(v.front(), v.back())(rng);
  };
  std::uniform_real_distribution<double> rate(-0.5, 0.5), speed(12.0, 40.0);
  double worst_lift_ratio = 0.0;
  for (int n = 0; n < 3000; ++n) {
    const double a = uniform(grid_.alpha), b = uniform(grid_.beta), de = uniform(grid_.elevator);
    const double da = uniform(grid_.aileron), dr = uniform(grid_.rudder);
    const FlightCondition fc = make_flight_condition(speed(rng), a, b, Vec3(rate(rng), rate(rng), rate(rng)), de, da, dr);
    const AeroCoefficients kt = table_.calc_coefficients(fc), kb = bm_.calc_coefficients(fc);
    const std::size_t i = std::min<std::size_t>(
        std::upper_bound(grid_.alpha.begin(), grid_.alpha.end(), a) - grid_.alpha.begin() - 1, grid_.alpha.size() - 2);
    const double a0 = grid_.alpha[i], a1 = grid_.alpha[i + 1];
    const double w = (a - a0) * (a1 - a);  // >= 0
    // Lift: nonlinear in alpha only (the elevator and rate terms are linear): the 1-D error
    // |f - L f| = |f''(xi)| (a - a0)(a1 - a) / 2 for some xi in the cell.
    const double lift_bound = second_derivative_bound(a0, a1, p) * w / 2.0;
    EXPECT_LE(std::abs(kt.C_L - kb.C_L), lift_bound + kCoefficientRoundingTol) << a;
    if (lift_bound > 1e-6) worst_lift_ratio = std::max(worst_lift_ratio, std::abs(kt.C_L - kb.C_L) / lift_bound);
    // Drag: the polar is quadratic in alpha (C_D'' = 2 k C_L_alpha^2), so the chord lies above it
    // by exactly k C_L_alpha^2 (a - a0)(a1 - a).
    EXPECT_NEAR(kt.C_D - kb.C_D, k_induced * p.C_L_alpha * p.C_L_alpha * w, kCoefficientRoundingTol) << a;
    // Linear in every variable: reproduced to rounding.
    EXPECT_NEAR(kt.C_m, kb.C_m, kCoefficientRoundingTol);
    EXPECT_NEAR(kt.C_Y, kb.C_Y, kCoefficientRoundingTol);
    EXPECT_NEAR(kt.C_ell, kb.C_ell, kCoefficientRoundingTol);
    EXPECT_NEAR(kt.C_n, kb.C_n, kCoefficientRoundingTol);
    // The forces carry the same errors through the stability-axes rotation.
    const Wrench wt = table_.calc_wrench(fc, Controls{}, kNoState), wb = bm_.calc_wrench(fc, Controls{}, kNoState);
    const double qS = fc.qbar * geo.area;
    const double dD = std::abs(kt.C_D - kb.C_D) + kCoefficientRoundingTol, dL = lift_bound + kCoefficientRoundingTol;
    const double ca = std::abs(std::cos(a)), sa = std::abs(std::sin(a));
    EXPECT_LE(std::abs(wt.F_B.x() - wb.F_B.x()), qS * (dD * ca + dL * sa));
    EXPECT_LE(std::abs(wt.F_B.z() - wb.F_B.z()), qS * (dD * sa + dL * ca));
    EXPECT_LE(std::abs(wt.F_B.y() - wb.F_B.y()), qS * kCoefficientRoundingTol);
    EXPECT_LE((wt.M_B - wb.M_B).cwiseAbs().maxCoeff(), qS * geo.span * kCoefficientRoundingTol);
  }
  // Non-vacuous: near the stall the errors come close to the bound.
  EXPECT_GT(worst_lift_ratio, 0.3);
}

TEST_F(TableFromBeardMcLain, ClampedOutsideTheGrid) {
  // Beyond alpha = 45 deg and beta = 20 deg the tables hold their edge values.
  const FlightCondition edge = make_flight_condition(25.0, 45 * kRadPerDeg, 20 * kRadPerDeg, Vec3::Zero(), 0.0, 0.0, 0.0);
  const FlightCondition out = make_flight_condition(25.0, 70 * kRadPerDeg, 35 * kRadPerDeg, Vec3::Zero(), 0.0, 0.0, 0.0);
  const AeroCoefficients ke = table_.calc_coefficients(edge), ko = table_.calc_coefficients(out);
  EXPECT_EQ(ko.C_L, ke.C_L);
  EXPECT_EQ(ko.C_D, ke.C_D);
  EXPECT_EQ(ko.C_Y, ke.C_Y);
  EXPECT_EQ(ko.C_n, ke.C_n);
}

TEST_F(TableFromBeardMcLain, CalcWrenchDoesNotAllocate) {
  const FlightCondition fc = make_flight_condition(25.0, 0.1, 0.05, Vec3(0.1, 0.2, 0.3), -0.1, 0.02, 0.01);
  const ForceComponent& component = table_;
  test::start_counting_allocations();
  Wrench sum;
  for (int i = 0; i < 100; ++i) sum += component.calc_wrench(fc, Controls{}, kNoState);
  EXPECT_EQ(test::stop_counting_allocations(), 0);
  EXPECT_TRUE(sum.F_B.allFinite());
  EXPECT_EQ(component.name(), "aero");
}

TEST_F(TableFromBeardMcLain, SymmetricFlightGivesNoLateralForceOrMoment) {
  for (double a = -0.5; a <= 0.8; a += 0.013) {
    for (double de : {-0.3, 0.0, 0.2}) {
      const Wrench w =
          table_.calc_wrench(make_flight_condition(25.0, a, 0.0, Vec3(0.0, 0.4, 0.0), de, 0.0, 0.0), Controls{}, kNoState);
      EXPECT_EQ(w.F_B.y(), 0.0);
      EXPECT_EQ(w.M_B.x(), 0.0);
      EXPECT_EQ(w.M_B.z(), 0.0);
    }
  }
}

/// 1-D table over `v` with values `y` at breakpoints `x`.
AeroTableParams table_1d(AeroVariable v, std::vector<double> x, std::vector<double> y) {
  AeroTableParams p;
  p.variables = {v};
  p.table.breakpoints = {std::move(x)};
  p.table.values = std::move(y);
  return p;
}

TEST(TableAero, WindAxesTablesAgreeWithConstantAero) {
  // Constant tables in wind axes are the ConstantAero model (an independent implementation).
  ConstantAeroParams c;
  c.C_D = 0.31, c.C_Y = -0.12, c.C_L = 0.84, c.C_ell = 0.02, c.C_m = -0.05, c.C_n = 0.013;
  c.C_ell_p = -0.4, c.C_ell_r = 0.1, c.C_m_q = -8.0, c.C_n_p = -0.03, c.C_n_r = -0.2;
  c.p_BoP_B = Vec3(0.05, 0.0, -0.02);
  TableAeroParams t;
  t.force_axes = AeroForceAxes::wind;
  const auto flat = [](double v) { return table_1d(AeroVariable::alpha, {-1.0, 1.0}, {v, v}); };
  t.C_D = {flat(c.C_D)}, t.C_Y = {flat(c.C_Y)}, t.C_L = {flat(c.C_L)};
  t.C_ell = {flat(c.C_ell)}, t.C_m = {flat(c.C_m)}, t.C_n = {flat(c.C_n)};
  t.C_ell_p = c.C_ell_p, t.C_ell_r = c.C_ell_r, t.C_m_q = c.C_m_q, t.C_n_p = c.C_n_p, t.C_n_r = c.C_n_r;
  t.p_BoP_B = c.p_BoP_B;
  const ReferenceGeometry geo{0.55, 2.9, 0.19};
  const TableAero table(t, geo);
  const ConstantAero constant(c, geo);
  for (double a : {-0.3, 0.0, 0.2, 0.5}) {
    for (double b : {-0.2, 0.0, 0.1}) {
      const FlightCondition fc = make_flight_condition(30.0, a, b, Vec3(0.2, -0.1, 0.3), 0.0, 0.0, 0.0);
      const Wrench wt = table.calc_wrench(fc, Controls{}, kNoState),
                   wc = constant.calc_wrench(fc, Controls{}, kNoState);
      EXPECT_LT((wt.F_B - wc.F_B).norm(), 1e-12 * fc.qbar);
      EXPECT_LT((wt.M_B - wc.M_B).norm(), 1e-12 * fc.qbar);
    }
  }
  // In wind axes the drag opposes the air-relative velocity, also with sideslip.
  TableAeroParams drag_only;
  drag_only.C_D = {flat(0.5)};
  const TableAero drag(drag_only, geo);
  const FlightCondition fc = make_flight_condition(30.0, 0.3, 0.2, Vec3::Zero(), 0.0, 0.0, 0.0);
  const Vec3 v_AB_B(std::cos(0.3) * std::cos(0.2), std::sin(0.2), std::sin(0.3) * std::cos(0.2));
  const Vec3 F = drag.calc_wrench(fc, Controls{}, kNoState).F_B;
  EXPECT_NEAR(F.dot(v_AB_B), -0.5 * fc.qbar * geo.area, 1e-12 * fc.qbar);
  EXPECT_LT(F.cross(v_AB_B).norm(), 1e-12 * fc.qbar);
}

TEST(TableAero, MachAndFlapTablesReadTheirInputs) {
  TableAeroParams t;
  t.C_D = {table_1d(AeroVariable::mach, {0.0, 0.5, 0.9}, {0.02, 0.02, 0.06})};
  t.C_L = {table_1d(AeroVariable::flaps, {0.0, 0.6}, {0.0, 0.9}),
           table_1d(AeroVariable::alpha, {-0.2, 0.3}, {-0.6, 0.9})};
  const TableAero table(t, ReferenceGeometry{});
  FlightCondition fc = make_flight_condition(20.0, 0.1, 0.0, Vec3::Zero(), 0.0, 0.0, 0.0);
  fc.mach = 0.7;
  fc.deflections.flaps = 0.2;
  const AeroCoefficients k = table.calc_coefficients(fc);
  EXPECT_NEAR(k.C_D, 0.04, 1e-15);
  EXPECT_NEAR(k.C_L, 0.3 + 0.3, 1e-15);  // flaps 1/3 of the way to 0.9; alpha 0.6 of the way from -0.6 to 0.9
}

TEST(TableAero, ZeroAirspeedGivesZeroWrench) {
  const BeardMcLainAero bm(aerosonde_mavsim2020(), aerosonde_geometry());
  const TableAero table(tables_from(bm, Grid{}), aerosonde_geometry());
  const Wrench w = table.calc_wrench(make_flight_condition(0.0, 0.0, 0.0, Vec3(0.3, 0.2, 0.1), 0.1, 0.1, 0.1), Controls{}, kNoState);
  EXPECT_EQ(w.F_B, Vec3::Zero());
  EXPECT_EQ(w.M_B, Vec3::Zero());
}

TEST(TableAero, Names) {
  EXPECT_EQ(to_string(AeroVariable::alpha), "alpha");
  EXPECT_EQ(to_string(AeroVariable::beta), "beta");
  EXPECT_EQ(to_string(AeroVariable::mach), "mach");
  EXPECT_EQ(to_string(AeroVariable::elevator), "elevator");
  EXPECT_EQ(to_string(AeroVariable::aileron), "aileron");
  EXPECT_EQ(to_string(AeroVariable::rudder), "rudder");
  EXPECT_EQ(to_string(AeroVariable::flaps), "flaps");
  EXPECT_EQ(to_string(AeroForceAxes::wind), "wind");
  EXPECT_EQ(to_string(AeroForceAxes::stability), "stability");
}

TEST(TableAero, ValidationMessages) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto with = [](const std::function<void(TableAeroParams&)>& change) {
    TableAeroParams p;
    p.C_L = {table_1d(AeroVariable::alpha, {-0.2, 0.3}, {-0.6, 0.9})};
    change(p);
    return message_of([&] { p.validate(); });
  };
  EXPECT_EQ(with([](TableAeroParams&) {}), "(no ConfigError)");
  EXPECT_EQ(with([](TableAeroParams& p) { p.force_axes = static_cast<AeroForceAxes>(4); }),
            "vehicle.aerodynamics.force_axes = 4: must be wind or stability");
  // A table's own rules, named by coefficient and index.
  EXPECT_EQ(with([](TableAeroParams& p) {
              p.C_L.push_back(table_1d(AeroVariable::beta, {0.0, 0.1, 0.1}, {0, 0, 0}));
            }),
            "vehicle.aerodynamics.C_L[1].breakpoints[0][2] = 0.1: must be greater than breakpoints[0][1] = 0.1 "
            "(strictly increasing)");
  EXPECT_EQ(with([&](TableAeroParams& p) {
              p.C_n = {table_1d(AeroVariable::beta, {nan, 0.1}, {0, 0})};
            }),
            "vehicle.aerodynamics.C_n[0].breakpoints[0][0] = nan: must be finite");
  EXPECT_EQ(with([](TableAeroParams& p) {
              p.C_m = {table_1d(AeroVariable::alpha, {0.0, 0.1}, {0, 0, 0})};
            }),
            "vehicle.aerodynamics.C_m[0].values: 3 values: must be 2 = 2 (one per grid point, last dimension fastest)");
  EXPECT_EQ(with([](TableAeroParams& p) {
              AeroTableParams t = table_1d(AeroVariable::alpha, {0.0, 0.1}, {0, 0});
              t.variables.push_back(AeroVariable::beta);
              p.C_D = {t};
            }),
            "vehicle.aerodynamics.C_D[0].variables: 2 variables for 1 breakpoint lists: must be one per dimension");
  EXPECT_EQ(
      with([](TableAeroParams& p) {
        p.C_Y = {table_1d(static_cast<AeroVariable>(9), {0.0, 0.1}, {0, 0})};
      }),
      "vehicle.aerodynamics.C_Y[0].variables[0] = 9: must be alpha, beta, mach, elevator, aileron, rudder or flaps");
  EXPECT_EQ(with([](TableAeroParams& p) {
              AeroTableParams t;
              t.variables = {AeroVariable::alpha, AeroVariable::beta, AeroVariable::alpha};
              t.table.breakpoints = {{0, 1}, {0, 1}, {0, 1}};
              t.table.values.assign(8, 0.0);
              p.C_ell = {t};
            }),
            "vehicle.aerodynamics.C_ell[0].variables[2] = alpha: must not repeat variables[0]");
  using P = TableAeroParams;
  const std::pair<const char*, double P::*> damping[] = {
      {"C_D_q", &P::C_D_q}, {"C_Y_p", &P::C_Y_p},     {"C_Y_r", &P::C_Y_r},
      {"C_L_q", &P::C_L_q}, {"C_ell_p", &P::C_ell_p}, {"C_ell_r", &P::C_ell_r},
      {"C_m_q", &P::C_m_q}, {"C_n_p", &P::C_n_p},     {"C_n_r", &P::C_n_r}};
  for (const auto& [key, member] : damping) {
    EXPECT_EQ(with([&, m = member](P& p) { p.*m = nan; }),
              std::string("vehicle.aerodynamics.") + key + " = nan: must be finite");
  }
  EXPECT_EQ(with([](P& p) { p.damping_min_airspeed = -1.0; }),
            "vehicle.aerodynamics.damping_min_airspeed_mps = -1: must be finite and > 0");
  EXPECT_EQ(with([&](P& p) { p.p_BoP_B = Vec3(nan, 0.0, 0.0); }),
            "vehicle.aerodynamics.reference_point_m = (nan, 0, 0): every component must be finite");
  // A custom prefix, and the constructor's checks (tables, geometry).
  TableAeroParams p;
  p.C_D = {table_1d(AeroVariable::mach, {0.0}, {0.02})};
  EXPECT_EQ(message_of([&] { p.validate("uav.aero"); }),
            "uav.aero.C_D[0].breakpoints[0]: 1 breakpoints: must have at least 2");
  EXPECT_EQ(message_of([&] { TableAero(p, ReferenceGeometry{}); }),
            "vehicle.aerodynamics.C_D[0].breakpoints[0]: 1 breakpoints: must have at least 2");
  EXPECT_EQ(message_of([&] {
              TableAero(TableAeroParams{}, ReferenceGeometry{-1.0, 1.0, 1.0});
            }),
            "vehicle.reference.area_m2 = -1: must be finite and > 0");
}

}  // namespace
}  // namespace uavdyn
