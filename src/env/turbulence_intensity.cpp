// Scale lengths and intensities of the continuous turbulence against height: MIL-F-8785C
// (3.7.2.1, 3.7.2.3, Figs. 7, 10, 11), the MIL-HDBK-1797 length convention and the 1000-2000 ft
// blend. Equations: uavdyn/env/turbulence.hpp, docs/models.md "Turbulence (Dryden and von Karman)".
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include <fmt/format.h>

#include "uavdyn/core/error.hpp"
#include "uavdyn/env/turbulence.hpp"

namespace uavdyn {

namespace {

/// Heights (ft) of MIL-F-8785C Fig. 7 as tabulated by JSBSim FGWinds ("Figure 7 from p. 49 of
/// MIL-F-8785C"), shared/refdata/turbulence_dryden_vonkarman/mil_f_8785c_fig7_high_altitude_sigma.csv.
constexpr std::array<double, 12> kFig7HeightFt = {500.0,   1750.0,  3750.0,  7500.0,  15000.0, 25000.0,
                                                  35000.0, 45000.0, 55000.0, 65000.0, 75000.0, 80000.0};

/// RMS intensity (ft/s) of Fig. 7 at those heights, one row per probability-of-exceedance curve
/// 1..7 (2e-1, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6).
constexpr std::array<std::array<double, 12>, 7> kFig7SigmaFtps = {{
    {3.2, 2.2, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {4.2, 3.6, 3.3, 1.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0},
    {8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0},
    {11.8, 13.0, 16.0, 15.1, 11.6, 9.7, 8.1, 8.2, 7.9, 4.9, 3.2, 2.1},
    {15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1},
    {18.7, 21.5, 28.4, 30.2, 30.7, 31.0, 25.2, 23.1, 17.5, 10.7, 8.4, 7.2},
}};

constexpr std::array<double, 7> kExceedanceProbability = {2e-1, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6};

void require_curve(int curve) {
  if (curve < 1 || curve > 7) {
    throw ConfigError(fmt::format("turbulence.exceedance_curve = {}: must be a MIL-F-8785C Fig. 7 curve 1..7", curve));
  }
}

double lerp(double a, double b, double f) { return a + (b - a) * f; }

}  // namespace

double calc_wind_speed_20ft(TurbulenceSeverity severity) {
  switch (severity) {
    case TurbulenceSeverity::light:
      return 15.0 * kTurbulenceMpsPerKnot;
    case TurbulenceSeverity::moderate:
      return 30.0 * kTurbulenceMpsPerKnot;
    case TurbulenceSeverity::severe:
      return 45.0 * kTurbulenceMpsPerKnot;
  }
  return 15.0 * kTurbulenceMpsPerKnot;
}

int calc_exceedance_curve(TurbulenceSeverity severity) {
  switch (severity) {
    case TurbulenceSeverity::light:
      return 3;
    case TurbulenceSeverity::moderate:
      return 4;
    case TurbulenceSeverity::severe:
      return 6;
  }
  return 3;
}

double calc_probability_of_exceedance(int curve) {
  require_curve(curve);
  return kExceedanceProbability[static_cast<std::size_t>(curve - 1)];
}

TurbulenceScales calc_low_altitude_scales(double h, double W20) {
  // MIL-F-8785C Figs. 10-11: h and L in ft.
  const double h_ft = std::clamp(h, kTurbulenceMinHeight, kTurbulenceLowAltitudeTop) / kTurbulenceMetresPerFoot;
  const double base = 0.177 + 0.000823 * h_ft;
  const double base_04 = std::pow(base, 0.4);  // one pow: base^1.2 = (base^0.4)^3
  TurbulenceScales s;
  s.L_w = h_ft * kTurbulenceMetresPerFoot;
  s.L_u = h_ft / (base_04 * base_04 * base_04) * kTurbulenceMetresPerFoot;
  s.L_v = s.L_u;
  s.sigma_w = 0.1 * W20;
  s.sigma_u = s.sigma_w / base_04;
  s.sigma_v = s.sigma_u;
  return s;
}

double calc_high_altitude_sigma(double h, int curve) {
  require_curve(curve);
  const auto& row = kFig7SigmaFtps[static_cast<std::size_t>(curve - 1)];
  const double h_ft = h / kTurbulenceMetresPerFoot;
  if (std::isnan(h_ft)) {
    return h_ft;
  }
  if (h_ft <= kFig7HeightFt.front()) {
    return row.front() * kTurbulenceMetresPerFoot;
  }
  if (h_ft >= kFig7HeightFt.back()) {
    return row.back() * kTurbulenceMetresPerFoot;
  }
  std::size_t i = 1;
  while (kFig7HeightFt[i] < h_ft) {
    ++i;
  }
  const double f = (h_ft - kFig7HeightFt[i - 1]) / (kFig7HeightFt[i] - kFig7HeightFt[i - 1]);
  return lerp(row[i - 1], row[i], f) * kTurbulenceMetresPerFoot;
}

TurbulenceScales calc_mil_scales(double h, TurbulenceSeverity severity, TurbulenceForm form) {
  const double W20 = calc_wind_speed_20ft(severity);
  if (!(h > kTurbulenceLowAltitudeTop)) {  // NaN goes here and stays NaN (std::clamp keeps it)
    return calc_low_altitude_scales(h, W20);
  }
  const double L_high =
      form == TurbulenceForm::von_karman ? kVonKarmanHighAltitudeScaleLength : kDrydenHighAltitudeScaleLength;
  const int curve = calc_exceedance_curve(severity);
  auto high = [&](double height) {
    const double sigma = calc_high_altitude_sigma(height, curve);
    return TurbulenceScales{L_high, L_high, L_high, sigma, sigma, sigma};
  };
  if (h >= kTurbulenceHighAltitudeBottom) {
    return high(h);
  }
  // 1000 ft < h < 2000 ft: each quantity linear in h between its low-altitude value at 1000 ft
  // and its medium/high-altitude value at 2000 ft (implementation choice).
  const TurbulenceScales lo = calc_low_altitude_scales(kTurbulenceLowAltitudeTop, W20);
  const TurbulenceScales hi = high(kTurbulenceHighAltitudeBottom);
  const double f = (h - kTurbulenceLowAltitudeTop) / (kTurbulenceHighAltitudeBottom - kTurbulenceLowAltitudeTop);
  return TurbulenceScales{lerp(lo.L_u, hi.L_u, f),         lerp(lo.L_v, hi.L_v, f),
                          lerp(lo.L_w, hi.L_w, f),         lerp(lo.sigma_u, hi.sigma_u, f),
                          lerp(lo.sigma_v, hi.sigma_v, f), lerp(lo.sigma_w, hi.sigma_w, f)};
}

TurbulenceScales calc_scales_1797_from_8785c(const TurbulenceScales& scales_8785c) {
  TurbulenceScales s = scales_8785c;
  s.L_v = 0.5 * scales_8785c.L_v;
  s.L_w = 0.5 * scales_8785c.L_w;
  return s;
}

TurbulenceScales calc_scales_8785c_from_1797(const TurbulenceScales& scales_1797) {
  TurbulenceScales s = scales_1797;
  s.L_v = 2.0 * scales_1797.L_v;
  s.L_w = 2.0 * scales_1797.L_w;
  return s;
}

}  // namespace uavdyn
