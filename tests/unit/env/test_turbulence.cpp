// Tests of uavdyn/env/turbulence.hpp (continuous Dryden and von Karman turbulence).
// Independent references:
// - shared/refdata/turbulence_dryden_vonkarman/README.md: the numbers to reproduce (h = 50 m,
//   W20 = 15 kt; 1000 ft; 1750 ft; Fig. 7 values);
// - low_altitude_scales_intensities_computed.csv (MIL-F-8785C formulas evaluated independently,
//   with the 1797 lengths), transcribed below unmodified;
// - mil_f_8785c_fig7_high_altitude_sigma.csv (JSBSim's copy of MIL-F-8785C Fig. 7), transcribed;
// - analytic identities: integral of each one-sided spectrum = sigma^2 (8785C 3.7.1.2); the
//   isotropy relation Phi_v = (Phi_u - Omega dPhi_u/dOmega) / 2; |H(j omega)|^2 = Phi(omega/V)/V;
//   the stationary covariance of a linear system (Lyapunov equation);
// - Beard & McLain (2012) sec. 4.4 filters (unit-intensity normalisation) and Table 4.1;
// - statistics of long simulated runs, with tolerances from the run length;
// - SplitMix64's published algorithm (seed derivation).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "allocation_counter.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/core/normal_stream.hpp"
#include "uavdyn/env/turbulence.hpp"

namespace uavdyn {
namespace {

using Complex = std::complex<double>;
constexpr double kFt = kTurbulenceMetresPerFoot;

// ---- Tolerances ---------------------------------------------------------------------------------
/// The README prints L to 0.01 m and sigma to 0.0001 m/s: half a unit of the last digit.
constexpr double kReadmeLengthTol = 0.005;   // m
constexpr double kReadmeSigmaTol = 0.00005;  // m/s
/// The CSV prints lengths to 1e-4 ft and sigmas to 1e-6 ft/s. One unit of the last digit: half a
/// unit for its rounding, and the h column itself is rounded (164.042 ft for 50 m, 5e-6 ft off),
/// which moves L_u by 1e-5 ft (dL_u/dh = 1.9 there).
constexpr double kCsvLengthTolFt = 1e-4;
constexpr double kCsvSigmaTolFtps = 1e-6;
/// Fig. 7 values are printed to 0.1 ft/s; at the table's own nodes the interpolation must return
/// them to rounding (ft <-> m conversions: a few ulps).
constexpr double kTableNodeTolFtps = 1e-12;
/// Identities between closed forms evaluated in double precision (a few ulps, a few operations).
constexpr double kRoundOffRel = 1e-12;
/// The frequency response of the state-space matrices, from a complex LU solve of at most 11 x 11
/// (measured: 2e-15 relative); 50 x that. The q and r outputs are differences
/// q_g = -(pi / (4 b)) (w_g - lag(w_g)) that cancel at low frequency by the factor tau omega
/// (tau = 4 b / (pi V) or 3 b / (pi V)), which multiplies their round-off by 1 / (tau omega)
/// (rate_output_tolerance).
constexpr double kFreqResponseRel = 1e-13;
/// Trapezoidal rule in log(Omega) over 80 decades with step 0.01: for these analytic integrands
/// the error is far below rounding; the sum of 8000 terms has rounding ~1e-13.
constexpr double kQuadratureRel = 1e-10;
/// Central difference with step 1e-5 Omega: truncation (1e-10) plus rounding (1e-16 / 1e-5).
constexpr double kDerivativeRel = 1e-8;
/// Von Karman rational approximations, |H|^2 V / Phi within this of 1 for L Omega <= 10 (8785C L)
/// (measured extremes: u -3.3 % / +2.8 %, v and w -4.5 % / +1.5 %).
constexpr double kVonKarmanFitRel = 0.05;
constexpr double kVonKarmanFitMaxLOmega = 10.0;
/// Number of standard errors allowed by the statistical tests (fixed seeds, so the outcome is
/// deterministic; 4 standard errors would fail by chance with probability 6e-5 for a new seed).
constexpr double kSigmas = 4.0;

std::string message_of(const auto& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no ConfigError)";
}

// ---- helpers --------------------------------------------------------------------------------

/// integral_0^inf f(Omega) dOmega with Omega = exp(y) / scale, trapezoidal in y.
template <class F>
double integrate_0_inf(F f, double scale) {
  const double dy = 0.01;
  double sum = 0.0;
  for (int i = 0; i <= 8000; ++i) {
    const double Omega = std::exp(-30.0 + dy * i) / scale;
    sum += f(Omega) * Omega;
  }
  return sum * dy;
}

/// H(j omega) = C (j omega I - A)^-1 B, 6 outputs x 6 noise inputs.
Eigen::MatrixXcd frequency_response(const TurbulenceStateSpace& ss, double omega) {
  const Eigen::Index n = ss.A.rows();
  const Eigen::MatrixXcd M = Complex(0.0, omega) * Eigen::MatrixXcd::Identity(n, n) - ss.A.cast<Complex>();
  return ss.C.cast<Complex>() * M.partialPivLu().solve(ss.B.cast<Complex>());
}

/// Stationary covariance P of x' = A x + B n for unit-intensity noise: A P + P A^T + B B^T = 0.
Eigen::MatrixXd stationary_covariance(const TurbulenceStateSpace& ss) {
  const Eigen::Index n = ss.A.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n * n, n * n);  // vec(A P + P A^T) = K vec(P)
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      K.block(i * n, j * n, n, n) += I(i, j) * ss.A + ss.A(i, j) * I;
    }
  }
  const Eigen::MatrixXd Q = ss.B * ss.B.transpose();
  const Eigen::VectorXd p = K.partialPivLu().solve(-Eigen::Map<const Eigen::VectorXd>(Q.data(), n * n));
  return Eigen::Map<const Eigen::MatrixXd>(p.data(), n, n);
}

/// The noise channel that drives each output u, v, w, p, q, r.
constexpr std::array<int, 6> kDrivingChannel = {0, 1, 2, 3, 2, 1};
constexpr std::array<TurbulenceAxis, 6> kAxes = {TurbulenceAxis::u, TurbulenceAxis::v, TurbulenceAxis::w,
                                                 TurbulenceAxis::p, TurbulenceAxis::q, TurbulenceAxis::r};

TurbulenceParams direct_params(TurbulenceForm form, const TurbulenceScales& s, double wingspan,
                               ScaleLengthConvention convention = ScaleLengthConvention::mil_f_8785c) {
  TurbulenceParams p;
  p.form = form;
  p.source = TurbulenceIntensitySource::direct;
  p.direct = s;
  p.wingspan = wingspan;
  p.convention = convention;
  return p;
}

/// A fixed-step run: RK4 on the filter states, noise held over each step (TurbulenceNoise::draw),
/// started at 0 and recorded after `burn` steps. Returns the RMS of u, v, w, p, q, r and, when
/// asked, the u series.
struct RunResult {
  std::array<double, 6> rms{};
  std::vector<double> u;
};

RunResult simulate(const TurbulenceModel& model, double V, double alt, double h, long steps, long burn,
                   std::uint64_t seed, bool keep_u) {
  constexpr int kN = TurbulenceModel::kMaxStateCount;
  const int n = model.state_count();
  std::array<double, kN> x{}, k1{}, k2{}, k3{}, k4{}, xs{};
  TurbulenceNoise noise(seed);
  std::array<double, 6> sum_sq{};
  RunResult out;
  if (keep_u) {
    out.u.reserve(static_cast<std::size_t>(steps));
  }
  for (long step = 0; step < burn + steps; ++step) {
    const std::array<double, 6> w = noise.draw(h);
    model.calc_state_derivative(x.data(), w, V, alt, k1.data());
    for (int i = 0; i < n; ++i) xs[i] = x[i] + 0.5 * h * k1[i];
    model.calc_state_derivative(xs.data(), w, V, alt, k2.data());
    for (int i = 0; i < n; ++i) xs[i] = x[i] + 0.5 * h * k2[i];
    model.calc_state_derivative(xs.data(), w, V, alt, k3.data());
    for (int i = 0; i < n; ++i) xs[i] = x[i] + h * k3[i];
    model.calc_state_derivative(xs.data(), w, V, alt, k4.data());
    for (int i = 0; i < n; ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    if (step < burn) {
      continue;
    }
    const Gust g = model.calc_gust(x.data(), V, alt);
    const std::array<double, 6> y = {g.v_B.x(), g.v_B.y(), g.v_B.z(), g.w_B.x(), g.w_B.y(), g.w_B.z()};
    for (std::size_t i = 0; i < 6; ++i) sum_sq[i] += y[i] * y[i];
    if (keep_u) out.u.push_back(y[0]);
  }
  for (std::size_t i = 0; i < 6; ++i) out.rms[i] = std::sqrt(sum_sq[i] / static_cast<double>(steps));
  return out;
}

/// Relative standard error of an RMS estimate over a run of length T_run of a process whose
/// variance estimate has relative standard error sqrt(2 T_c / T_run) (exponential correlation of
/// time T_c: var(s^2) = (2 / T_run) integral R^2 = 2 sigma^4 T_c / T_run); the RMS has half of it.
double rms_standard_error(double T_c, double T_run) { return 0.5 * std::sqrt(2.0 * T_c / T_run); }

// =================================================================================================
// Scale lengths and intensities
// =================================================================================================

TEST(TurbulenceScales, ReadmeNumbersAt50mLight) {
  const TurbulenceScales s = calc_low_altitude_scales(50.0, 15.0 * kTurbulenceMpsPerKnot);
  EXPECT_NEAR(s.L_u, 202.29, kReadmeLengthTol);
  EXPECT_NEAR(s.L_v, 202.29, kReadmeLengthTol);
  EXPECT_NEAR(s.L_w, 50.0, 1e-12);
  EXPECT_NEAR(s.sigma_w, 0.7717, kReadmeSigmaTol);
  EXPECT_NEAR(s.sigma_u, 1.2296, kReadmeSigmaTol);
  EXPECT_NEAR(s.sigma_v, 1.2296, kReadmeSigmaTol);
  // The same through the severity and the full-altitude model.
  const TurbulenceScales m = calc_mil_scales(50.0, TurbulenceSeverity::light, TurbulenceForm::dryden);
  EXPECT_DOUBLE_EQ(m.L_u, s.L_u);
  EXPECT_DOUBLE_EQ(m.sigma_u, s.sigma_u);
}

TEST(TurbulenceScales, At1000ftLengthIsHeightAndIntensitiesEqual) {
  for (const auto sev : {TurbulenceSeverity::light, TurbulenceSeverity::moderate, TurbulenceSeverity::severe}) {
    const double W20 = calc_wind_speed_20ft(sev);
    const TurbulenceScales s = calc_low_altitude_scales(1000.0 * kFt, W20);
    EXPECT_NEAR(s.L_u / kFt, 1000.0, 1e-9);
    EXPECT_NEAR(s.L_v / kFt, 1000.0, 1e-9);
    EXPECT_NEAR(s.L_w / kFt, 1000.0, 1e-9);
    EXPECT_NEAR(s.sigma_w, 0.1 * W20, 1e-15);
    EXPECT_NEAR(s.sigma_u, 0.1 * W20, 1e-12);
  }
}

TEST(TurbulenceScales, SeverityMapping) {
  EXPECT_DOUBLE_EQ(calc_wind_speed_20ft(TurbulenceSeverity::light), 15.0 * 1852.0 / 3600.0);
  EXPECT_DOUBLE_EQ(calc_wind_speed_20ft(TurbulenceSeverity::moderate), 30.0 * 1852.0 / 3600.0);
  EXPECT_DOUBLE_EQ(calc_wind_speed_20ft(TurbulenceSeverity::severe), 45.0 * 1852.0 / 3600.0);
  EXPECT_EQ(calc_exceedance_curve(TurbulenceSeverity::light), 3);
  EXPECT_EQ(calc_exceedance_curve(TurbulenceSeverity::moderate), 4);
  EXPECT_EQ(calc_exceedance_curve(TurbulenceSeverity::severe), 6);
  EXPECT_DOUBLE_EQ(calc_probability_of_exceedance(3), 1e-2);
  EXPECT_DOUBLE_EQ(calc_probability_of_exceedance(4), 1e-3);
  EXPECT_DOUBLE_EQ(calc_probability_of_exceedance(6), 1e-5);
}

/// low_altitude_scales_intensities_computed.csv: h_ft, W20_kt, sigma_w, sigma_u = sigma_v (ft/s),
/// L_w, L_u = L_v (8785C, ft), L_w, L_u, L_v (1797, ft).
struct LowAltitudeRow {
  double h_ft, W20_kt, sigma_w, sigma_u, Lw_8785c, Lu_8785c, Lw_1797, Lu_1797, Lv_1797;
};
constexpr LowAltitudeRow kLowAltitudeCsv[] = {
    {10, 15, 2.531715, 4.969701, 10.0000, 75.6391, 5.0000, 75.6391, 37.8196},
    {10, 30, 5.063430, 9.939402, 10.0000, 75.6391, 5.0000, 75.6391, 37.8196},
    {10, 45, 7.595144, 14.909103, 10.0000, 75.6391, 5.0000, 75.6391, 37.8196},
    {20, 15, 2.531715, 4.884030, 20.0000, 143.5888, 10.0000, 143.5888, 71.7944},
    {20, 30, 5.063430, 9.768060, 20.0000, 143.5888, 10.0000, 143.5888, 71.7944},
    {20, 45, 7.595144, 14.652089, 20.0000, 143.5888, 10.0000, 143.5888, 71.7944},
    {50, 15, 2.531715, 4.654925, 50.0000, 310.7876, 25.0000, 310.7876, 155.3938},
    {50, 30, 5.063430, 9.309850, 50.0000, 310.7876, 25.0000, 310.7876, 155.3938},
    {50, 45, 7.595144, 13.964775, 50.0000, 310.7876, 25.0000, 310.7876, 155.3938},
    {100, 15, 2.531715, 4.344040, 100.0000, 505.1693, 50.0000, 505.1693, 252.5847},
    {100, 30, 5.063430, 8.688079, 100.0000, 505.1693, 50.0000, 505.1693, 252.5847},
    {100, 45, 7.595144, 13.032119, 100.0000, 505.1693, 50.0000, 505.1693, 252.5847},
    {164.042, 15, 2.531715, 4.034124, 164.0420, 663.6798, 82.0210, 663.6798, 331.8399},
    {164.042, 30, 5.063430, 8.068249, 164.0420, 663.6798, 82.0210, 663.6798, 331.8399},
    {164.042, 45, 7.595144, 12.102373, 164.0420, 663.6798, 82.0210, 663.6798, 331.8399},
    {200, 15, 2.531715, 3.890520, 200.0000, 725.7860, 100.0000, 725.7860, 362.8930},
    {200, 30, 5.063430, 7.781040, 200.0000, 725.7860, 100.0000, 725.7860, 362.8930},
    {200, 45, 7.595144, 11.671559, 200.0000, 725.7860, 100.0000, 725.7860, 362.8930},
    {300, 15, 2.531715, 3.568695, 300.0000, 840.2435, 150.0000, 840.2435, 420.1217},
    {300, 30, 5.063430, 7.137390, 300.0000, 840.2435, 150.0000, 840.2435, 420.1217},
    {300, 45, 7.595144, 10.706084, 300.0000, 840.2435, 150.0000, 840.2435, 420.1217},
    {500, 15, 2.531715, 3.129797, 500.0000, 944.6572, 250.0000, 944.6572, 472.3286},
    {500, 30, 5.063430, 6.259594, 500.0000, 944.6572, 250.0000, 944.6572, 472.3286},
    {500, 45, 7.595144, 9.389391, 500.0000, 944.6572, 250.0000, 944.6572, 472.3286},
    {700, 15, 2.531715, 2.835788, 700.0000, 983.7276, 350.0000, 983.7276, 491.8638},
    {700, 30, 5.063430, 5.671575, 700.0000, 983.7276, 350.0000, 983.7276, 491.8638},
    {700, 45, 7.595144, 8.507363, 700.0000, 983.7276, 350.0000, 983.7276, 491.8638},
    {1000, 15, 2.531715, 2.531715, 1000.0000, 1000.0000, 500.0000, 1000.0000, 500.0000},
    {1000, 30, 5.063430, 5.063430, 1000.0000, 1000.0000, 500.0000, 1000.0000, 500.0000},
    {1000, 45, 7.595144, 7.595144, 1000.0000, 1000.0000, 500.0000, 1000.0000, 500.0000},
};

TEST(TurbulenceScales, LowAltitudeCsvRows) {
  for (const LowAltitudeRow& r : kLowAltitudeCsv) {
    SCOPED_TRACE(testing::Message() << "h = " << r.h_ft << " ft, W20 = " << r.W20_kt << " kt");
    const TurbulenceScales s = calc_low_altitude_scales(r.h_ft * kFt, r.W20_kt * kTurbulenceMpsPerKnot);
    EXPECT_NEAR(s.sigma_w / kFt, r.sigma_w, kCsvSigmaTolFtps);
    EXPECT_NEAR(s.sigma_u / kFt, r.sigma_u, kCsvSigmaTolFtps);
    EXPECT_NEAR(s.sigma_v / kFt, r.sigma_u, kCsvSigmaTolFtps);
    EXPECT_NEAR(s.L_w / kFt, r.Lw_8785c, kCsvLengthTolFt);
    EXPECT_NEAR(s.L_u / kFt, r.Lu_8785c, kCsvLengthTolFt);
    EXPECT_NEAR(s.L_v / kFt, r.Lu_8785c, kCsvLengthTolFt);
    const TurbulenceScales s97 = calc_scales_1797_from_8785c(s);
    EXPECT_NEAR(s97.L_w / kFt, r.Lw_1797, kCsvLengthTolFt);
    EXPECT_NEAR(s97.L_u / kFt, r.Lu_1797, kCsvLengthTolFt);
    EXPECT_NEAR(s97.L_v / kFt, r.Lv_1797, kCsvLengthTolFt);
    EXPECT_DOUBLE_EQ(s97.sigma_u, s.sigma_u);
    const TurbulenceScales back = calc_scales_8785c_from_1797(s97);
    EXPECT_DOUBLE_EQ(back.L_v, s.L_v);
    EXPECT_DOUBLE_EQ(back.L_w, s.L_w);
  }
}

TEST(TurbulenceScales, LowAltitudeClampsBelow10ft) {
  const double W20 = calc_wind_speed_20ft(TurbulenceSeverity::moderate);
  const TurbulenceScales at10 = calc_low_altitude_scales(10.0 * kFt, W20);
  for (const double h : {0.0, -5.0, 1.0, 10.0 * kFt - 1e-9}) {
    const TurbulenceScales s = calc_low_altitude_scales(h, W20);
    EXPECT_DOUBLE_EQ(s.L_u, at10.L_u);
    EXPECT_DOUBLE_EQ(s.L_w, at10.L_w);
    EXPECT_DOUBLE_EQ(s.sigma_u, at10.sigma_u);
  }
}

/// mil_f_8785c_fig7_high_altitude_sigma.csv (ft/s), curves 1..7 at 500 ... 80000 ft.
constexpr std::array<double, 12> kFig7Ft = {500,   1750,  3750,  7500,  15000, 25000,
                                            35000, 45000, 55000, 65000, 75000, 80000};
constexpr double kFig7Csv[7][12] = {
    {3.2, 2.2, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {4.2, 3.6, 3.3, 1.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0},
    {8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0},
    {11.8, 13.0, 16.0, 15.1, 11.6, 9.7, 8.1, 8.2, 7.9, 4.9, 3.2, 2.1},
    {15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1},
    {18.7, 21.5, 28.4, 30.2, 30.7, 31.0, 25.2, 23.1, 17.5, 10.7, 8.4, 7.2},
};

TEST(TurbulenceScales, HighAltitudeSigmaFig7) {
  // The README's two numbers through the severities.
  EXPECT_NEAR(calc_high_altitude_sigma(15000.0 * kFt, calc_exceedance_curve(TurbulenceSeverity::moderate)) / kFt, 8.0,
              kTableNodeTolFtps);
  EXPECT_NEAR(calc_high_altitude_sigma(25000.0 * kFt, calc_exceedance_curve(TurbulenceSeverity::severe)) / kFt, 20.0,
              kTableNodeTolFtps);
  const TurbulenceScales m = calc_mil_scales(15000.0 * kFt, TurbulenceSeverity::moderate, TurbulenceForm::dryden);
  EXPECT_NEAR(m.sigma_u / kFt, 8.0, kTableNodeTolFtps);
  EXPECT_NEAR(m.sigma_v / kFt, 8.0, kTableNodeTolFtps);
  EXPECT_NEAR(m.sigma_w / kFt, 8.0, kTableNodeTolFtps);
  // Every node of every curve.
  for (int c = 1; c <= 7; ++c) {
    for (std::size_t j = 0; j < kFig7Ft.size(); ++j) {
      EXPECT_NEAR(calc_high_altitude_sigma(kFig7Ft[j] * kFt, c) / kFt, kFig7Csv[c - 1][j], kTableNodeTolFtps)
          << "curve " << c << " at " << kFig7Ft[j] << " ft";
    }
    // Linear between nodes, held beyond the ends.
    EXPECT_NEAR(calc_high_altitude_sigma(20000.0 * kFt, c) / kFt, 0.5 * (kFig7Csv[c - 1][4] + kFig7Csv[c - 1][5]),
                kTableNodeTolFtps);
    EXPECT_NEAR(calc_high_altitude_sigma(10000.0 * kFt, c) / kFt,
                kFig7Csv[c - 1][3] + (2500.0 / 7500.0) * (kFig7Csv[c - 1][4] - kFig7Csv[c - 1][3]), 1e-12);
    EXPECT_NEAR(calc_high_altitude_sigma(100.0 * kFt, c) / kFt, kFig7Csv[c - 1][0], kTableNodeTolFtps);
    EXPECT_NEAR(calc_high_altitude_sigma(90000.0 * kFt, c) / kFt, kFig7Csv[c - 1][11], kTableNodeTolFtps);
  }
  EXPECT_EQ(message_of([] { (void)calc_high_altitude_sigma(1000.0, 0); }),
            "turbulence.exceedance_curve = 0: must be a MIL-F-8785C Fig. 7 curve 1..7");
  EXPECT_EQ(message_of([] { (void)calc_probability_of_exceedance(8); }),
            "turbulence.exceedance_curve = 8: must be a MIL-F-8785C Fig. 7 curve 1..7");
}

TEST(TurbulenceScales, MediumHighAltitudeLengths) {
  for (const double h_ft : {2000.0, 2500.0, 10000.0, 40000.0}) {
    const TurbulenceScales d = calc_mil_scales(h_ft * kFt, TurbulenceSeverity::light, TurbulenceForm::dryden);
    EXPECT_NEAR(d.L_u / kFt, 1750.0, 1e-9);
    EXPECT_NEAR(d.L_v / kFt, 1750.0, 1e-9);
    EXPECT_NEAR(d.L_w / kFt, 1750.0, 1e-9);
    const TurbulenceScales k = calc_mil_scales(h_ft * kFt, TurbulenceSeverity::light, TurbulenceForm::von_karman);
    EXPECT_NEAR(k.L_u / kFt, 2500.0, 1e-9);
    EXPECT_NEAR(k.L_w / kFt, 2500.0, 1e-9);
    // In the 1797 convention: L_u = 2 L_v = 2 L_w = 1750 ft.
    const TurbulenceScales d97 = calc_scales_1797_from_8785c(d);
    EXPECT_NEAR(d97.L_u / kFt, 1750.0, 1e-9);
    EXPECT_NEAR(d97.L_v / kFt, 875.0, 1e-9);
    EXPECT_NEAR(d97.L_w / kFt, 875.0, 1e-9);
  }
}

TEST(TurbulenceScales, BlendBetween1000And2000ftIsLinearAndContinuous) {
  for (const auto form : {TurbulenceForm::dryden, TurbulenceForm::von_karman}) {
    for (const auto sev : {TurbulenceSeverity::light, TurbulenceSeverity::moderate, TurbulenceSeverity::severe}) {
      const auto at = [&](double h_ft) { return calc_mil_scales(h_ft * kFt, sev, form); };
      const TurbulenceScales lo = at(1000.0);
      const TurbulenceScales hi = at(2000.0);
      const TurbulenceScales just_above = at(1000.0 + 1e-7);
      const TurbulenceScales just_below = at(2000.0 - 1e-7);
      EXPECT_NEAR(just_above.L_u, lo.L_u, 1e-6);
      EXPECT_NEAR(just_above.sigma_u, lo.sigma_u, 1e-9);
      EXPECT_NEAR(just_above.sigma_w, lo.sigma_w, 1e-9);
      EXPECT_NEAR(just_below.L_w, hi.L_w, 1e-6);
      EXPECT_NEAR(just_below.sigma_v, hi.sigma_v, 1e-9);
      const TurbulenceScales mid = at(1500.0);
      EXPECT_NEAR(mid.L_u, 0.5 * (lo.L_u + hi.L_u), 1e-9);
      EXPECT_NEAR(mid.L_w, 0.5 * (lo.L_w + hi.L_w), 1e-9);
      EXPECT_NEAR(mid.sigma_u, 0.5 * (lo.sigma_u + hi.sigma_u), 1e-12);
      EXPECT_NEAR(mid.sigma_w, 0.5 * (lo.sigma_w + hi.sigma_w), 1e-12);
      // The end values are the two models'.
      EXPECT_NEAR(lo.L_u / kFt, 1000.0, 1e-9);
      EXPECT_NEAR(lo.sigma_u, 0.1 * calc_wind_speed_20ft(sev), 1e-12);
      EXPECT_NEAR(hi.sigma_u, calc_high_altitude_sigma(2000.0 * kFt, calc_exceedance_curve(sev)), 1e-15);
      EXPECT_NEAR(hi.L_u / kFt, form == TurbulenceForm::dryden ? 1750.0 : 2500.0, 1e-9);
    }
  }
}

// =================================================================================================
// Spectra
// =================================================================================================

const TurbulenceScales kLowScales8785c = calc_low_altitude_scales(50.0, 15.0 * kTurbulenceMpsPerKnot);
constexpr double kSpan = 2.8956;

TEST(TurbulenceSpectra, IntegralIsVariance) {
  // 8785C 3.7.1.2: the spectra are one-sided, integral_0^inf Phi dOmega = sigma^2.
  const TurbulenceScales s8 = kLowScales8785c;
  const TurbulenceScales s97 = calc_scales_1797_from_8785c(s8);
  // The von Karman constant 1.339 is the printed value of a = sqrt(pi) Gamma(1/3) / (pi Gamma(5/6)),
  // which makes the integrals exactly sigma^2; with 1.339 they are sigma^2 a / 1.339.
  const double a_exact = std::sqrt(kPi) * std::tgamma(1.0 / 3.0) / (kPi * std::tgamma(5.0 / 6.0));
  EXPECT_NEAR(a_exact, 1.339, 0.0005);
  for (const auto conv : {ScaleLengthConvention::mil_f_8785c, ScaleLengthConvention::mil_hdbk_1797}) {
    const TurbulenceScales& s = conv == ScaleLengthConvention::mil_f_8785c ? s8 : s97;
    const std::array<double, 3> var = {s.sigma_u * s.sigma_u, s.sigma_v * s.sigma_v, s.sigma_w * s.sigma_w};
    for (std::size_t a = 0; a < 3; ++a) {
      const double dryden =
          integrate_0_inf([&](double O) { return calc_dryden_spectrum(kAxes[a], O, s, kSpan, conv); }, s8.L_u);
      EXPECT_NEAR(dryden / var[a], 1.0, kQuadratureRel) << "Dryden axis " << a;
      const double vk =
          integrate_0_inf([&](double O) { return calc_von_karman_spectrum(kAxes[a], O, s, kSpan, conv); }, s8.L_u);
      EXPECT_NEAR(vk / var[a], a_exact / 1.339, kQuadratureRel) << "von Karman axis " << a;
    }
    const double p =
        integrate_0_inf([&](double O) { return calc_dryden_spectrum(TurbulenceAxis::p, O, s, kSpan, conv); }, kSpan);
    const double sigma_p = calc_sigma_p(s8.sigma_w, s8.L_w, kSpan);
    EXPECT_NEAR(p / (sigma_p * sigma_p), 1.0, kQuadratureRel);
  }
}

TEST(TurbulenceSpectra, IsotropyRelatesLateralToLongitudinal) {
  // Isotropic turbulence: Phi_v(Omega) = (Phi_u(Omega) - Omega dPhi_u/dOmega) / 2 with the same L
  // in the 8785C forms, and with L_v = L_u / 2 in the 1797 forms (which confirms the 1797
  // medium/high-altitude lengths L_u = 2 L_v = 2 L_w).
  const double L = 1750.0 * kFt;
  const TurbulenceScales s8{L, L, L, 2.0, 2.0, 2.0};
  const TurbulenceScales s97{L, L / 2, L / 2, 2.0, 2.0, 2.0};
  using Fn = double (*)(TurbulenceAxis, double, const TurbulenceScales&, double, ScaleLengthConvention);
  for (const Fn phi : {Fn{&calc_dryden_spectrum}, Fn{&calc_von_karman_spectrum}}) {
    for (const double LO : {0.01, 0.1, 0.5, 1.0, 3.0, 20.0}) {
      const double O = LO / L;
      const double d = 1e-5 * O;
      const auto u = [&](double x) { return phi(TurbulenceAxis::u, x, s8, kSpan, ScaleLengthConvention::mil_f_8785c); };
      const double dudO = (u(O + d) - u(O - d)) / (2.0 * d);
      const double expected = 0.5 * (u(O) - O * dudO);
      EXPECT_NEAR(phi(TurbulenceAxis::v, O, s8, kSpan, ScaleLengthConvention::mil_f_8785c) / expected, 1.0,
                  kDerivativeRel);
      EXPECT_NEAR(phi(TurbulenceAxis::w, O, s8, kSpan, ScaleLengthConvention::mil_f_8785c) / expected, 1.0,
                  kDerivativeRel);
      EXPECT_NEAR(phi(TurbulenceAxis::v, O, s97, kSpan, ScaleLengthConvention::mil_hdbk_1797) / expected, 1.0,
                  kDerivativeRel);
    }
  }
}

TEST(TurbulenceSpectra, EachDocumentWithItsOwnLengthsGivesTheSameSpectra) {
  const TurbulenceScales s8 = kLowScales8785c;
  const TurbulenceScales s97 = calc_scales_1797_from_8785c(s8);
  for (const double LO : {0.0, 1e-3, 0.1, 0.7, 1.0, 4.0, 50.0}) {
    const double O = LO / s8.L_w;
    for (const TurbulenceAxis axis : kAxes) {
      const double d8 = calc_dryden_spectrum(axis, O, s8, kSpan, ScaleLengthConvention::mil_f_8785c);
      const double d97 = calc_dryden_spectrum(axis, O, s97, kSpan, ScaleLengthConvention::mil_hdbk_1797);
      const double k8 = calc_von_karman_spectrum(axis, O, s8, kSpan, ScaleLengthConvention::mil_f_8785c);
      const double k97 = calc_von_karman_spectrum(axis, O, s97, kSpan, ScaleLengthConvention::mil_hdbk_1797);
      if (d8 == 0.0) {  // q and r at Omega = 0
        EXPECT_EQ(d97, 0.0);
        continue;
      }
      EXPECT_NEAR(d97 / d8, 1.0, kRoundOffRel) << "Dryden axis " << static_cast<int>(axis) << " L Omega " << LO;
      // 1797 prints 2.678 for 2 x 1.339: equal to 1 part in 1e16 (the product is exact in decimal).
      EXPECT_NEAR(k97 / k8, 1.0, kRoundOffRel) << "von Karman axis " << static_cast<int>(axis);
    }
  }
}

TEST(TurbulenceSpectra, MixingTheDocumentsIsAFactorOfTwoInScaleLength) {
  const TurbulenceScales s8 = kLowScales8785c;
  const TurbulenceScales s97 = calc_scales_1797_from_8785c(s8);
  for (const auto axis : {TurbulenceAxis::v, TurbulenceAxis::w}) {
    // 8785C formula fed the 1797 lengths: half the scale length, so half the spectrum at Omega = 0
    // and the same spectrum at half the frequency: Phi(Omega; L / 2) = Phi(Omega / 2; L) / 2 ...
    const double right0 = calc_dryden_spectrum(axis, 0.0, s8, kSpan, ScaleLengthConvention::mil_f_8785c);
    const double mixed0 = calc_dryden_spectrum(axis, 0.0, s97, kSpan, ScaleLengthConvention::mil_f_8785c);
    EXPECT_NEAR(right0 / mixed0, 2.0, kRoundOffRel);
    // ... and the 1797 formula fed the 8785C lengths: twice the scale length.
    const double mixed0b = calc_dryden_spectrum(axis, 0.0, s8, kSpan, ScaleLengthConvention::mil_hdbk_1797);
    EXPECT_NEAR(mixed0b / right0, 2.0, kRoundOffRel);
    for (const double O : {0.001, 0.01, 0.05}) {
      const double mixed = calc_dryden_spectrum(axis, O, s97, kSpan, ScaleLengthConvention::mil_f_8785c);
      const double right_half = calc_dryden_spectrum(axis, 0.5 * O, s8, kSpan, ScaleLengthConvention::mil_f_8785c);
      EXPECT_NEAR(mixed / (0.5 * right_half), 1.0, kRoundOffRel);
      const double mixed_vk = calc_von_karman_spectrum(axis, O, s97, kSpan, ScaleLengthConvention::mil_f_8785c);
      const double right_vk = calc_von_karman_spectrum(axis, 0.5 * O, s8, kSpan, ScaleLengthConvention::mil_f_8785c);
      EXPECT_NEAR(mixed_vk / (0.5 * right_vk), 1.0, kRoundOffRel);
    }
  }
  // In the model: direct lengths read in the 1797 convention are doubled for v and w.
  const TurbulenceModel m97(direct_params(TurbulenceForm::dryden, s97, kSpan, ScaleLengthConvention::mil_hdbk_1797));
  const TurbulenceModel m8(direct_params(TurbulenceForm::dryden, s8, kSpan));
  const TurbulenceModel mixed(direct_params(TurbulenceForm::dryden, s97, kSpan));  // 1797 lengths read as 8785C
  EXPECT_DOUBLE_EQ(m97.calc_scales(0.0).L_v, s8.L_v);
  EXPECT_DOUBLE_EQ(m97.calc_scales(0.0).L_w, s8.L_w);
  const double V = 25.0;
  const Eigen::MatrixXcd H97 = frequency_response(m97.calc_state_space(V, 0.0), 0.0);
  const Eigen::MatrixXcd H8 = frequency_response(m8.calc_state_space(V, 0.0), 0.0);
  const Eigen::MatrixXcd Hmix = frequency_response(mixed.calc_state_space(V, 0.0), 0.0);
  for (int a = 1; a <= 2; ++a) {
    EXPECT_NEAR(std::norm(H97(a, a)) / std::norm(H8(a, a)), 1.0, kFreqResponseRel);
    EXPECT_NEAR(std::norm(H8(a, a)) / std::norm(Hmix(a, a)), 2.0, kFreqResponseRel);
  }
}

TEST(TurbulenceSpectra, MilTransferFunctionsMatchSpectraExactly) {
  // |H(j omega)|^2 = Phi(omega / V) / V: the MIL filters as written, both conventions, each with
  // its own lengths, all six components.
  const double V = 25.0;
  const TurbulenceScales s8 = kLowScales8785c;
  const TurbulenceScales s97 = calc_scales_1797_from_8785c(s8);
  for (const auto conv : {ScaleLengthConvention::mil_f_8785c, ScaleLengthConvention::mil_hdbk_1797}) {
    const TurbulenceScales& s = conv == ScaleLengthConvention::mil_f_8785c ? s8 : s97;
    for (int i = 0; i <= 80; ++i) {
      const double omega = std::pow(10.0, -3.0 + 0.075 * i) * V / s8.L_w;
      for (const TurbulenceAxis axis : kAxes) {
        const Complex H = calc_dryden_transfer_function(axis, Complex(0.0, omega), V, s, kSpan, conv);
        const double phi = calc_dryden_spectrum(axis, omega / V, s, kSpan, conv) / V;
        EXPECT_NEAR(std::norm(H) / phi, 1.0, kRoundOffRel) << "axis " << static_cast<int>(axis) << " omega " << omega;
        // The same for the von Karman p filter, which is the Dryden one.
        if (axis == TurbulenceAxis::p) {
          const Complex Hk = calc_von_karman_transfer_function(axis, Complex(0.0, omega), V, s, kSpan, conv);
          EXPECT_NEAR(std::norm(Hk) / (calc_von_karman_spectrum(axis, omega / V, s, kSpan, conv) / V), 1.0,
                      kRoundOffRel);
        }
      }
    }
  }
}

TEST(TurbulenceSpectra, VonKarmanRationalFiltersWithinStatedBound) {
  const double V = 40.0;
  const double L = 2500.0 * kFt;
  const TurbulenceScales s8{L, L, L, 2.0, 2.0, 2.0};
  const TurbulenceScales s97 = calc_scales_1797_from_8785c(s8);
  double worst = 0.0;
  for (const auto conv : {ScaleLengthConvention::mil_f_8785c, ScaleLengthConvention::mil_hdbk_1797}) {
    const TurbulenceScales& s = conv == ScaleLengthConvention::mil_f_8785c ? s8 : s97;
    for (int i = 0; i <= 200; ++i) {
      const double LO = std::pow(10.0, -3.0 + 4.0 * i / 200.0);
      if (LO > kVonKarmanFitMaxLOmega) break;
      const double omega = LO / L * V;
      for (const TurbulenceAxis axis : kAxes) {
        const Complex H = calc_von_karman_transfer_function(axis, Complex(0.0, omega), V, s, kSpan, conv);
        const double ratio = std::norm(H) / (calc_von_karman_spectrum(axis, omega / V, s, kSpan, conv) / V);
        worst = std::max(worst, std::abs(ratio - 1.0));
        EXPECT_NEAR(ratio, 1.0, kVonKarmanFitRel) << "axis " << static_cast<int>(axis) << " L Omega " << LO;
      }
    }
  }
  EXPECT_GT(worst, 0.04);  // the bound is not loose: the approximation error reaches 4.5 %
}

// =================================================================================================
// The state-space model
// =================================================================================================

TEST(TurbulenceModel, StateLayout) {
  const TurbulenceModel dryden{TurbulenceParams{}};
  EXPECT_EQ(dryden.state_count(), 8);
  EXPECT_EQ(dryden.state_names(), (std::vector<std::string>{"turb_u_1_mps", "turb_v_1_mps", "turb_v_2_mps", "turb_w_1_mps",
                                                            "turb_w_2_mps", "turb_p_1_radps", "turb_q_1_mps",
                                                            "turb_r_1_mps"}));
  TurbulenceParams p;
  p.form = TurbulenceForm::von_karman;
  const TurbulenceModel vk(p);
  EXPECT_EQ(vk.state_count(), 11);
  EXPECT_EQ(vk.state_count(), TurbulenceModel::kMaxStateCount);
  EXPECT_EQ(vk.state_names(),
            (std::vector<std::string>{"turb_u_1_mps", "turb_u_2_mps", "turb_v_1_mps", "turb_v_2_mps",
                                      "turb_v_3_mps", "turb_w_1_mps", "turb_w_2_mps", "turb_w_3_mps",
                                      "turb_p_1_radps", "turb_q_1_mps", "turb_r_1_mps"}));
}

/// kFreqResponseRel for output a (0..5 = u, v, w, p, q, r) at omega, with the cancellation of the
/// q and r outputs.
double rate_output_tolerance(std::size_t a, double omega, double V, double wingspan) {
  if (a < 4) {
    return kFreqResponseRel;
  }
  const double tau = (a == 4 ? 4.0 : 3.0) * wingspan / (kPi * V);
  return kFreqResponseRel / std::min(1.0, tau * omega);
}

/// Each model output from its noise channel equals sqrt(pi) x the MIL filter (the unit-intensity
/// normalisation), so |H|^2 / pi = Phi(omega / V) / V; the other channels do not reach it.
void check_state_space_against_mil(const TurbulenceModel& model, double V, double h) {
  const TurbulenceScales s = model.calc_scales(h);
  const TurbulenceStateSpace ss = model.calc_state_space(V, h);
  const bool vk = model.params().form == TurbulenceForm::von_karman;
  const double L_min = std::min({s.L_u, s.L_v, s.L_w});
  for (int i = 0; i <= 120; ++i) {
    const double omega = std::pow(10.0, -3.0 + 0.05 * i) * V / L_min;
    const Eigen::MatrixXcd H = frequency_response(ss, omega);
    for (std::size_t a = 0; a < 6; ++a) {
      const Complex mil =
          vk ? calc_von_karman_transfer_function(kAxes[a], Complex(0.0, omega), V, s, model.params().wingspan)
             : calc_dryden_transfer_function(kAxes[a], Complex(0.0, omega), V, s, model.params().wingspan);
      const Complex h_out = H(static_cast<Eigen::Index>(a), kDrivingChannel[a]);
      const double tol = rate_output_tolerance(a, omega, V, model.params().wingspan);
      EXPECT_LT(std::abs(h_out - std::sqrt(kPi) * mil), tol * std::abs(std::sqrt(kPi) * mil))
          << "output " << a << " omega " << omega;
      if (!vk) {
        const double phi = calc_dryden_spectrum(kAxes[a], omega / V, s, model.params().wingspan) / V;
        EXPECT_NEAR(std::norm(h_out) / kPi / phi, 1.0, 2.0 * tol) << "output " << a;
      }
      for (int ch = 0; ch < 6; ++ch) {
        if (ch != kDrivingChannel[a]) {
          EXPECT_LT(std::abs(H(static_cast<Eigen::Index>(a), ch)), 1e-14 * std::abs(h_out));
        }
      }
    }
  }
}

TEST(TurbulenceModel, FrequencyResponseIsSqrtPiTimesMilFilterDryden) {
  TurbulenceParams p;  // mil_altitude, light
  const TurbulenceModel model(p);
  check_state_space_against_mil(model, 25.0, 50.0);            // low altitude
  check_state_space_against_mil(model, 25.0, 1500.0 * kFt);    // blend band
  check_state_space_against_mil(model, 120.0, 20000.0 * kFt);  // high altitude
}

TEST(TurbulenceModel, FrequencyResponseIsSqrtPiTimesMilFilterVonKarman) {
  TurbulenceParams p;
  p.form = TurbulenceForm::von_karman;
  p.severity = TurbulenceSeverity::severe;
  const TurbulenceModel model(p);
  check_state_space_against_mil(model, 25.0, 50.0);
  check_state_space_against_mil(model, 120.0, 20000.0 * kFt);
}

TEST(TurbulenceModel, MatchesBeardMcLainUnitIntensityFilters) {
  // Beard & McLain (2012) eq. 4.14-4.16 with Table 4.1 "low altitude, light":
  // H_u = sigma_u sqrt(2 Va / L_u) / (s + Va / L_u),
  // H_v = sigma_v sqrt(3 Va / L_v) (s + Va / (sqrt(3) L_v)) / (s + Va / L_v)^2 (w alike); written
  // for unit-intensity noise, they must equal the model's filters.
  const TurbulenceScales bm{200.0, 200.0, 50.0, 1.06, 1.06, 0.7};
  const TurbulenceModel model(direct_params(TurbulenceForm::dryden, bm, kSpan));
  const double Va = 25.0;
  const TurbulenceStateSpace ss = model.calc_state_space(Va, 0.0);
  for (const double omega : {0.0, 0.01, 0.1, 0.5, 1.0, 5.0, 30.0}) {
    const Complex s(0.0, omega);
    const Eigen::MatrixXcd H = frequency_response(ss, omega);
    const Complex Hu = bm.sigma_u * std::sqrt(2.0 * Va / bm.L_u) / (s + Va / bm.L_u);
    const auto Hvw = [&](double sigma, double L) {
      return sigma * std::sqrt(3.0 * Va / L) * (s + Va / (std::sqrt(3.0) * L)) / ((s + Va / L) * (s + Va / L));
    };
    EXPECT_LT(std::abs(H(0, 0) - Hu), kFreqResponseRel * std::abs(Hu));
    EXPECT_LT(std::abs(H(1, 1) - Hvw(bm.sigma_v, bm.L_v)), kFreqResponseRel * std::abs(Hvw(bm.sigma_v, bm.L_v)));
    EXPECT_LT(std::abs(H(2, 2) - Hvw(bm.sigma_w, bm.L_w)), kFreqResponseRel * std::abs(Hvw(bm.sigma_w, bm.L_w)));
  }
}

TEST(TurbulenceModel, StationaryCovarianceGivesTheVariances) {
  // Lyapunov equation with unit-intensity noise: the output variances are sigma^2 for the Dryden
  // filters (the noise normalisation), sigma_p^2 for p, and the integrals of Phi_q, Phi_r.
  const TurbulenceModel model{TurbulenceParams{}};
  const double V = 25.0;
  const double h = 50.0;
  const TurbulenceScales s = model.calc_scales(h);
  const TurbulenceStateSpace ss = model.calc_state_space(V, h);
  const Eigen::MatrixXd Y = ss.C * stationary_covariance(ss) * ss.C.transpose();
  EXPECT_NEAR(Y(0, 0) / (s.sigma_u * s.sigma_u), 1.0, 1e-12);
  EXPECT_NEAR(Y(1, 1) / (s.sigma_v * s.sigma_v), 1.0, 1e-12);
  EXPECT_NEAR(Y(2, 2) / (s.sigma_w * s.sigma_w), 1.0, 1e-12);
  const double sigma_p = calc_sigma_p(s.sigma_w, s.L_w, kSpan);
  EXPECT_NEAR(Y(3, 3) / (sigma_p * sigma_p), 1.0, 1e-12);
  const double var_q =
      integrate_0_inf([&](double O) { return calc_dryden_spectrum(TurbulenceAxis::q, O, s, kSpan); }, kSpan);
  const double var_r =
      integrate_0_inf([&](double O) { return calc_dryden_spectrum(TurbulenceAxis::r, O, s, kSpan); }, kSpan);
  EXPECT_NEAR(Y(4, 4) / var_q, 1.0, kQuadratureRel);
  EXPECT_NEAR(Y(5, 5) / var_r, 1.0, kQuadratureRel);
  // Independent components: u, v, w, p uncorrelated.
  EXPECT_NEAR(Y(0, 1), 0.0, 1e-15);
  EXPECT_NEAR(Y(1, 2), 0.0, 1e-15);
  EXPECT_NEAR(Y(2, 3), 0.0, 1e-15);
  // The variances do not depend on V (states normalised in the time T = L / V).
  const TurbulenceStateSpace ss2 = model.calc_state_space(3.0 * V, h);
  const Eigen::MatrixXd Y2 = ss2.C * stationary_covariance(ss2) * ss2.C.transpose();
  EXPECT_NEAR(Y2(0, 0) / Y(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(Y2(2, 2) / Y(2, 2), 1.0, 1e-12);
}

TEST(TurbulenceModel, VonKarmanFilterVariances) {
  // The rational filters fall off as Omega^-2 instead of Omega^-5/3: their variances are the
  // integrals of |H|^2 (computed here independently by quadrature of the MIL transfer functions),
  // 0.969 sigma_u^2 and 0.962 sigma_v^2, not sigma^2.
  const double L = 300.0;
  const double V = 30.0;
  const TurbulenceScales s{L, L, L, 1.5, 1.5, 1.5};
  const TurbulenceModel model(direct_params(TurbulenceForm::von_karman, s, kSpan));
  const TurbulenceStateSpace ss = model.calc_state_space(V, 0.0);
  const Eigen::MatrixXd Y = ss.C * stationary_covariance(ss) * ss.C.transpose();
  for (std::size_t a = 0; a < 3; ++a) {
    const double var = integrate_0_inf(
        [&](double w) { return std::norm(calc_von_karman_transfer_function(kAxes[a], Complex(0.0, w), V, s, kSpan)); },
        L / V);
    EXPECT_NEAR(Y(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(a)) / var, 1.0, kQuadratureRel);
    EXPECT_NEAR(var / (1.5 * 1.5), a == 0 ? 0.9687 : 0.9623, 0.0001);
  }
}

TEST(TurbulenceModel, DerivativeAndGustAreTheStateSpace) {
  for (const auto form : {TurbulenceForm::dryden, TurbulenceForm::von_karman}) {
    TurbulenceParams p;
    p.form = form;
    p.severity = TurbulenceSeverity::moderate;
    const TurbulenceModel model(p);
    const int n = model.state_count();
    for (const double h : {30.0, 450.0, 3000.0}) {
      const TurbulenceStateSpace ss = model.calc_state_space(33.0, h);
      std::array<double, TurbulenceModel::kMaxStateCount> x{}, xdot{};
      Eigen::VectorXd xv(n);
      for (int i = 0; i < n; ++i) {
        x[static_cast<std::size_t>(i)] = std::sin(1.3 * i + 0.2);
        xv[i] = x[static_cast<std::size_t>(i)];
      }
      const std::array<double, 6> noise = {0.3, -1.2, 0.7, 2.1, -0.4, 0.9};
      Eigen::VectorXd nv(6);
      for (int i = 0; i < 6; ++i) nv[i] = noise[static_cast<std::size_t>(i)];
      model.calc_state_derivative(x.data(), noise, 33.0, h, xdot.data());
      const Eigen::VectorXd expected = ss.A * xv + ss.B * nv;
      for (int i = 0; i < n; ++i) {
        EXPECT_NEAR(xdot[static_cast<std::size_t>(i)], expected[i], 1e-12 * (1.0 + std::abs(expected[i])));
      }
      const Gust g = model.calc_gust(x.data(), 33.0, h);
      const Eigen::VectorXd y = ss.C * xv;
      const std::array<double, 6> got = {g.v_B.x(), g.v_B.y(), g.v_B.z(), g.w_B.x(), g.w_B.y(), g.w_B.z()};
      for (int i = 0; i < 6; ++i) EXPECT_NEAR(got[static_cast<std::size_t>(i)], y[i], 1e-13);
      // noise[4], noise[5] are not used.
      std::array<double, 6> noise2 = noise;
      noise2[4] = 100.0;
      noise2[5] = -100.0;
      std::array<double, TurbulenceModel::kMaxStateCount> xdot2{};
      model.calc_state_derivative(x.data(), noise2, 33.0, h, xdot2.data());
      EXPECT_EQ(xdot, xdot2);
    }
  }
}

TEST(TurbulenceModel, AirspeedBelowMinimumIsRaisedToIt) {
  const TurbulenceModel model{TurbulenceParams{}};
  std::array<double, 8> x{0.1, 0.2, -0.3, 0.4, 0.5, -0.01, 0.2, 0.1}, a{}, b{};
  const std::array<double, 6> noise = {1, 1, 1, 1, 1, 1};
  model.calc_state_derivative(x.data(), noise, 0.0, 50.0, a.data());
  model.calc_state_derivative(x.data(), noise, kTurbulenceMinAirspeed, 50.0, b.data());
  EXPECT_EQ(a, b);
  for (const double v : a) EXPECT_TRUE(std::isfinite(v));
}

TEST(TurbulenceModel, StepFunctionsDoNotAllocate) {
  for (const auto form : {TurbulenceForm::dryden, TurbulenceForm::von_karman}) {
    TurbulenceParams p;
    p.form = form;
    const TurbulenceModel model(p);
    TurbulenceNoise noise(1);
    std::array<double, TurbulenceModel::kMaxStateCount> x{}, xdot{};
    double sink = 0.0;
    test::start_counting_allocations();
    for (int i = 0; i < 100; ++i) {
      const std::array<double, 6> n = noise.draw(0.01);
      model.calc_state_derivative(x.data(), n, 25.0, 10.0 * i, xdot.data());
      const Gust g = model.calc_gust(x.data(), 25.0, 10.0 * i);
      sink += g.v_B.x() + g.w_B.z() + xdot[0];
      x[0] += 0.01 * xdot[0];
    }
    EXPECT_EQ(test::stop_counting_allocations(), 0);
    EXPECT_TRUE(std::isfinite(sink));
  }
}

// =================================================================================================
// Long runs: RMS and autocorrelation
// =================================================================================================

TEST(TurbulenceRuns, IsotropicDrydenRmsAndAutocorrelation) {
  // Direct scales L = 100 m, V = 25 m/s: T = L / V = 4 s. Step T / 25, which is 1/6 of the fastest
  // rate filter, 3 b / (pi V) with b = L / 4: zero-order-held noise changes a first-order filter's
  // variance by (h / tau)^2 / 12 < 0.3 % there, 1.3e-4 for u. Run 40000 T after 50 T of burn-in.
  const double L = 100.0, V = 25.0, T = L / V, b = L / 4.0;
  const TurbulenceScales s{L, L, L, 1.5, 1.2, 0.9};
  const TurbulenceModel model(direct_params(TurbulenceForm::dryden, s, b));
  const double h = T / 25.0;
  const long steps = 40000L * 25L;
  const RunResult r = simulate(model, V, 0.0, h, steps, 50L * 25L, calc_run_seed(2024, 0), true);
  const double T_run = static_cast<double>(steps) * h;
  // RMS: relative standard error from the run length with T_c = T (u: exact for the exponential
  // correlation; v, w, q, r decorrelate faster, so it bounds them).
  const double tol = kSigmas * rms_standard_error(T, T_run);  // 1.4 %
  RecordProperty("rms_u_over_sigma_u", std::to_string(r.rms[0] / s.sigma_u));
  RecordProperty("rms_v_over_sigma_v", std::to_string(r.rms[1] / s.sigma_v));
  RecordProperty("rms_w_over_sigma_w", std::to_string(r.rms[2] / s.sigma_w));
  RecordProperty(
      "rms_p_q_r_over_expected",
      std::to_string(r.rms[3] / calc_sigma_p(s.sigma_w, s.L_w, b)) + " " +
          std::to_string(r.rms[4] /
                         std::sqrt(integrate_0_inf(
                             [&](double O) { return calc_dryden_spectrum(TurbulenceAxis::q, O, s, b); }, b))) +
          " " +
          std::to_string(r.rms[5] /
                         std::sqrt(integrate_0_inf(
                             [&](double O) { return calc_dryden_spectrum(TurbulenceAxis::r, O, s, b); }, b))));
  RecordProperty("rms_tolerance", std::to_string(tol));
  EXPECT_NEAR(r.rms[0] / s.sigma_u, 1.0, tol);
  EXPECT_NEAR(r.rms[1] / s.sigma_v, 1.0, tol);
  EXPECT_NEAR(r.rms[2] / s.sigma_w, 1.0, tol);
  // The tolerance resolves the sqrt(pi) trap: filters normalised for noise of intensity pi but fed
  // unit-intensity samples would give sigma / sqrt(pi) = 0.56 sigma.
  EXPECT_GT(std::abs(r.rms[0] / s.sigma_u - 1.0 / std::sqrt(kPi)), 20.0 * tol);
  const double sigma_p = calc_sigma_p(s.sigma_w, s.L_w, b);
  EXPECT_NEAR(r.rms[3] / sigma_p, 1.0, kSigmas * rms_standard_error(4.0 * b / (kPi * V), T_run));
  const double var_q = integrate_0_inf([&](double O) { return calc_dryden_spectrum(TurbulenceAxis::q, O, s, b); }, b);
  const double var_r = integrate_0_inf([&](double O) { return calc_dryden_spectrum(TurbulenceAxis::r, O, s, b); }, b);
  EXPECT_NEAR(r.rms[4] / std::sqrt(var_q), 1.0, tol);
  EXPECT_NEAR(r.rms[5] / std::sqrt(var_r), 1.0, tol);
  // Autocorrelation of u: R_u(tau) = sigma_u^2 exp(-V tau / L_u). Standard error of R(tau)/sigma^2
  // (Bartlett, continuous time, exponential correlation):
  // sqrt((T + (2 tau + T) exp(-2 tau / T)) / T_run).
  const std::size_t N = r.u.size();
  for (const double lag_T : {0.25, 0.5, 1.0, 2.0}) {
    const std::size_t k = static_cast<std::size_t>(std::lround(lag_T * T / h));
    double sum = 0.0;
    for (std::size_t i = 0; i + k < N; ++i) sum += r.u[i] * r.u[i + k];
    const double rho = sum / static_cast<double>(N - k) / (s.sigma_u * s.sigma_u);
    const double tau = static_cast<double>(k) * h;
    const double se = std::sqrt((T + (2.0 * tau + T) * std::exp(-2.0 * tau / T)) / T_run);
    RecordProperty("rho_u_lag_" + std::to_string(lag_T), std::to_string(rho) + " expected " +
                                                             std::to_string(std::exp(-V * tau / L)) + " tol " +
                                                             std::to_string(kSigmas * se));
    EXPECT_NEAR(rho, std::exp(-V * tau / L), kSigmas * se) << "lag " << lag_T << " T";
  }
}

TEST(TurbulenceRuns, LowAltitudeMilDrydenRms) {
  // h = 50 m, light: sigma_u = sigma_v = 1.2296 m/s, sigma_w = 0.7717 m/s (README), with the
  // Aerosonde span. T_u = 202.29 / 25 = 8.1 s, T_w = 2 s; step 0.055 s = T_w / 36 (ZOH variance
  // error 6e-5), half the fastest rate lag 3 b / (pi V) (RK4 stable; p, q, r not checked here);
  // 5000 T_u.
  const TurbulenceModel model{TurbulenceParams{}};
  const double V = 25.0, alt = 50.0;
  const TurbulenceScales s = model.calc_scales(alt);
  const double T_u = s.L_u / V;
  const double h = 3.0 * kSpan / (kPi * V) / 2.0;
  const long steps = static_cast<long>(5000.0 * T_u / h);
  const RunResult r =
      simulate(model, V, alt, h, steps, static_cast<long>(50.0 * T_u / h), calc_run_seed(2024, 1), false);
  const double T_run = static_cast<double>(steps) * h;
  RecordProperty("rms_u_v_w_mps",
                 std::to_string(r.rms[0]) + " " + std::to_string(r.rms[1]) + " " + std::to_string(r.rms[2]));
  RecordProperty("tol_u_w", std::to_string(kSigmas * rms_standard_error(T_u, T_run)) + " " +
                                std::to_string(kSigmas * rms_standard_error(s.L_w / V, T_run)));
  EXPECT_NEAR(r.rms[0] / 1.2296, 1.0, kSigmas * rms_standard_error(T_u, T_run) + kReadmeSigmaTol / 1.2296);
  EXPECT_NEAR(r.rms[1] / 1.2296, 1.0, kSigmas * rms_standard_error(T_u, T_run) + kReadmeSigmaTol / 1.2296);
  EXPECT_NEAR(r.rms[2] / 0.7717, 1.0, kSigmas * rms_standard_error(s.L_w / V, T_run) + kReadmeSigmaTol / 0.7717);
}

TEST(TurbulenceRuns, VonKarmanRmsMatchesFilterVariance) {
  const double L = 100.0, V = 25.0, T = L / V, b = L / 4.0;
  const TurbulenceScales s{L, L, L, 1.5, 1.2, 0.9};
  const TurbulenceModel model(direct_params(TurbulenceForm::von_karman, s, b));
  const TurbulenceStateSpace ss = model.calc_state_space(V, 0.0);
  const Eigen::MatrixXd Y = ss.C * stationary_covariance(ss) * ss.C.transpose();
  // The fastest von Karman lag is 0.0898 T (v, w): step T / 60 keeps h / tau < 0.19.
  const double h = T / 60.0;
  const long steps = 20000L * 60L;
  const RunResult r = simulate(model, V, 0.0, h, steps, 50L * 60L, calc_run_seed(2024, 2), false);
  const double tol = kSigmas * rms_standard_error(T, static_cast<double>(steps) * h);  // 2 %
  RecordProperty("rms_over_filter_rms",
                 std::to_string(r.rms[0] / std::sqrt(Y(0, 0))) + " " + std::to_string(r.rms[1] / std::sqrt(Y(1, 1))) +
                     " " + std::to_string(r.rms[2] / std::sqrt(Y(2, 2))) + " tol " + std::to_string(tol));
  RecordProperty("rms_over_sigma", std::to_string(r.rms[0] / s.sigma_u) + " " + std::to_string(r.rms[1] / s.sigma_v) +
                                       " " + std::to_string(r.rms[2] / s.sigma_w));
  for (Eigen::Index a = 0; a < 3; ++a) {
    EXPECT_NEAR(r.rms[static_cast<std::size_t>(a)] / std::sqrt(Y(a, a)), 1.0, tol) << "axis " << a;
  }
}

// =================================================================================================
// Noise and seeds
// =================================================================================================

TEST(TurbulenceNoise, SplitMix64Seeds) {
  // The first three outputs of SplitMix64 started at 0 (splitmix64.c), the first one the
  // well-known 0xE220A8397B1DCDAF.
  EXPECT_EQ(calc_run_seed(0, 0), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(calc_run_seed(0, 1), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(calc_run_seed(0, 2), 0x06C45D188009454FULL);
  // Distinct runs of one base give distinct seeds.
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t i = 0; i < 1000; ++i) seeds.push_back(calc_run_seed(12345, i));
  std::sort(seeds.begin(), seeds.end());
  EXPECT_EQ(std::adjacent_find(seeds.begin(), seeds.end()), seeds.end());
}

TEST(TurbulenceNoise, SameSeedSameSamplesBitForBit) {
  TurbulenceNoise a(calc_run_seed(99, 3));
  TurbulenceNoise b(calc_run_seed(99, 3));
  TurbulenceNoise other(calc_run_seed(99, 4));
  for (int i = 0; i < 5000; ++i) {
    const std::array<double, 6> x = a.draw(0.01);
    (void)other.draw(0.02);  // another stream in between changes nothing
    const std::array<double, 6> y = b.draw(0.01);
    ASSERT_EQ(std::memcmp(x.data(), y.data(), sizeof(x)), 0) << "draw " << i;
  }
  EXPECT_EQ(a.seed(), calc_run_seed(99, 3));
  // The whole turbulence run is reproducible too.
  const TurbulenceModel model{TurbulenceParams{}};
  const RunResult r1 = simulate(model, 25.0, 50.0, 0.02, 20000, 0, 7, true);
  const RunResult r2 = simulate(model, 25.0, 50.0, 0.02, 20000, 0, 7, true);
  ASSERT_EQ(r1.u.size(), r2.u.size());
  EXPECT_EQ(std::memcmp(r1.u.data(), r2.u.data(), r1.u.size() * sizeof(double)), 0);
}

// The stream is the one docs/models.md names: the NormalStream started at calc_run_seed(seed XOR
// "turbulnc", 0), each draw scaled by 1/sqrt(h); its words are SplitMix64's, whose first output
// from state 0 is the published 0xE220A8397B1DCDAF (checked above through calc_run_seed).
TEST(TurbulenceNoise, IsTheDocumentedNormalStream) {
  EXPECT_EQ(kTurbulenceSeedSalt, 0x74757262756c6e63ULL);  // "turbulnc" in ASCII
  const char salt[] = "turbulnc";
  std::uint64_t ascii = 0;
  for (int i = 0; i < 8; ++i) ascii = (ascii << 8) | static_cast<unsigned char>(salt[i]);
  EXPECT_EQ(ascii, kTurbulenceSeedSalt);
  const std::uint64_t seed = 2026;
  TurbulenceNoise noise(seed);
  NormalStream stream(calc_run_seed(seed ^ kTurbulenceSeedSalt, 0));
  const double h = 0.01;
  for (int i = 0; i < 1000; ++i) {
    const std::array<double, 6> x = noise.draw(h);
    for (double v : x) {
      ASSERT_EQ(v, stream.normal() * (1.0 / std::sqrt(h))) << "draw " << i;
    }
  }
}

TEST(TurbulenceNoise, VarianceAndIndependence) {
  // N draws of 6 channels: sample variance = 1 / h within 4 sqrt(2 / N) relative; sample
  // correlations between channels and between two runs' streams within 4 / sqrt(N) of 0.
  const int N = 200000;
  const double h = 0.005;
  TurbulenceNoise run0(calc_run_seed(2024, 0));
  TurbulenceNoise run1(calc_run_seed(2024, 1));
  std::array<double, 6> sum{}, sum_sq{};
  double cross01 = 0.0, cross_runs = 0.0, cross_runs_lag = 0.0, prev1 = 0.0;
  for (int i = 0; i < N; ++i) {
    const std::array<double, 6> a = run0.draw(h);
    const std::array<double, 6> b = run1.draw(h);
    for (std::size_t c = 0; c < 6; ++c) {
      sum[c] += a[c];
      sum_sq[c] += a[c] * a[c];
    }
    cross01 += a[0] * a[1];
    cross_runs += a[0] * b[0];
    cross_runs_lag += a[0] * prev1;
    prev1 = b[0];
  }
  const double var_expected = 1.0 / h;
  for (std::size_t c = 0; c < 6; ++c) {
    EXPECT_NEAR(sum_sq[c] / N / var_expected, 1.0, kSigmas * std::sqrt(2.0 / N)) << "channel " << c;
    EXPECT_NEAR(sum[c] / N / std::sqrt(var_expected), 0.0, kSigmas / std::sqrt(N)) << "channel " << c;
  }
  const double corr_tol = kSigmas / std::sqrt(static_cast<double>(N));
  EXPECT_NEAR(cross01 / N / var_expected, 0.0, corr_tol);
  EXPECT_NEAR(cross_runs / N / var_expected, 0.0, corr_tol);
  EXPECT_NEAR(cross_runs_lag / N / var_expected, 0.0, corr_tol);
}

// =================================================================================================
// Validation
// =================================================================================================

TEST(TurbulenceParams, DefaultsAreValid) {
  EXPECT_NO_THROW(TurbulenceParams{}.validate());  // direct values unused by mil_altitude
}

TEST(TurbulenceParams, ValidationMessages) {
  const auto msg = [](auto edit, const std::string& prefix = "turbulence") {
    TurbulenceParams p = direct_params(TurbulenceForm::dryden, TurbulenceScales{200, 200, 50, 1.06, 1.06, 0.7}, 2.0);
    edit(p);
    return message_of([&] { p.validate(prefix); });
  };
  EXPECT_EQ(msg([](TurbulenceParams& p) { p.wingspan = -1.0; }), "turbulence.wingspan_m = -1: must be finite and > 0");
  EXPECT_EQ(msg([](TurbulenceParams& p) { p.wingspan = std::nan(""); }),
            "turbulence.wingspan_m = nan: must be finite and > 0");
  EXPECT_EQ(msg([](TurbulenceParams& p) { p.direct.L_u = 0.0; }),
            "turbulence.direct.L_u_m = 0: must be finite and > 0");
  EXPECT_EQ(msg([](TurbulenceParams& p) { p.direct.L_v = -3.0; }),
            "turbulence.direct.L_v_m = -3: must be finite and > 0");
  EXPECT_EQ(msg([](TurbulenceParams& p) { p.direct.L_w = std::numeric_limits<double>::infinity(); }),
            "turbulence.direct.L_w_m = inf: must be finite and > 0");
  EXPECT_EQ(msg([](TurbulenceParams& p) { p.direct.sigma_u = -0.5; }),
            "turbulence.direct.sigma_u_mps = -0.5: must be finite and >= 0");
  EXPECT_EQ(msg([](TurbulenceParams& p) { p.direct.sigma_v = std::nan(""); }),
            "turbulence.direct.sigma_v_mps = nan: must be finite and >= 0");
  EXPECT_EQ(msg([](TurbulenceParams& p) { p.direct.sigma_w = -1.0; }),
            "turbulence.direct.sigma_w_mps = -1: must be finite and >= 0");
  EXPECT_EQ(msg([](TurbulenceParams& p) { p.form = static_cast<TurbulenceForm>(7); }),
            "turbulence.form = 7: must be dryden or von_karman");
  EXPECT_EQ(msg([](TurbulenceParams& p) { p.source = static_cast<TurbulenceIntensitySource>(5); }),
            "turbulence.source = 5: must be mil_altitude or direct");
  EXPECT_EQ(msg([](TurbulenceParams& p) { p.severity = static_cast<TurbulenceSeverity>(3); }),
            "turbulence.severity = 3: must be light, moderate or severe");
  EXPECT_EQ(msg([](TurbulenceParams& p) { p.convention = static_cast<ScaleLengthConvention>(2); }),
            "turbulence.convention = 2: must be mil_f_8785c or mil_hdbk_1797");
  EXPECT_EQ(msg([](TurbulenceParams& p) { p.wingspan = 0.0; }, "scenario.turbulence"),
            "scenario.turbulence.wingspan_m = 0: must be finite and > 0");
  // The model validates on construction.
  TurbulenceParams bad;
  bad.wingspan = -2.0;
  EXPECT_EQ(message_of([&] { TurbulenceModel m(bad); }), "turbulence.wingspan_m = -2: must be finite and > 0");
  // Sigma = 0 is allowed (a calm axis).
  TurbulenceParams calm = direct_params(TurbulenceForm::dryden, TurbulenceScales{200, 200, 50, 0, 0, 0}, 2.0);
  EXPECT_NO_THROW(calm.validate());
}

}  // namespace
}  // namespace uavdyn
