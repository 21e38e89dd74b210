#pragma once
/// @file
/// Continuous turbulence, its choices and its scales: the forms, severities and conventions of
/// MIL-F-8785C (5 Nov 1980, sec. 3.7) and MIL-HDBK-1797 (19 Dec 1997, and 1797B), and the scale
/// lengths and intensities against height. docs/models.md, "Turbulence (Dryden and von Karman)".
/// Units: SI inside; the standards' altitude formulas are evaluated in ft and converted here.

#include <string>

namespace uavdyn {

// ---- units of the standards ----------------------------------------------------------------------

/// One international foot in metres (exact).
inline constexpr double kTurbulenceMetresPerFoot = 0.3048;
/// One knot in m/s (1852 m per hour, exact).
inline constexpr double kTurbulenceMpsPerKnot = 1852.0 / 3600.0;

// ---- choices -----------------------------------------------------------------------------------

/// The spectral form of the continuous turbulence.
enum class TurbulenceForm {
  dryden,      ///< rational spectra, exact finite-order filters (8785C 3.7.2.1 "Dryden form")
  von_karman,  ///< spectra with exponents 5/6, 11/6; rational approximation filters (MathWorks)
};

/// Which document's scale lengths a set of lengths L_v, L_w is written for. The physics is the
/// same: MIL-HDBK-1797 writes the v and w spectra with 2 L_v and 2 L_w where MIL-F-8785C writes
/// L_v and L_w, so L_v,1797 = L_v,8785C / 2 and L_w,1797 = L_w,8785C / 2 (L_u is the same). Each
/// document's formulas with its own lengths give the same spectra; mixing them is a factor of two
/// in the scale length.
enum class ScaleLengthConvention {
  mil_f_8785c,    ///< L_u = L_v = h/(0.177 + 0.000823 h)^1.2, L_w = h at low altitude
  mil_hdbk_1797,  ///< L_u = 2 L_v at every height, L_w = h / 2 at low altitude
};

/// Turbulence severity: W20 = 15 / 30 / 45 kt at low altitude and probability of exceedance
/// 1e-2 / 1e-3 / 1e-5 (MIL-F-8785C Fig. 7 curves 3 / 4 / 6) at medium/high altitude.
enum class TurbulenceSeverity { light, moderate, severe };

/// How the model obtains sigma and L.
enum class TurbulenceIntensitySource {
  mil_altitude,  ///< from the height with the MIL-F-8785C models and a severity
  direct,        ///< given directly (Beard & McLain 2012, Table 4.1 style), constant with height
};

/// A component of the turbulence: linear velocities u, v, w and angular rates p, q, r.
enum class TurbulenceAxis { u, v, w, p, q, r };

/// Scale lengths (m) and RMS intensities (m/s) of the three linear components. Which document's
/// lengths it holds is said by whoever fills it (see ScaleLengthConvention).
struct TurbulenceScales {
  double L_u = 0.0;      ///< longitudinal scale length (m)
  double L_v = 0.0;      ///< lateral scale length (m)
  double L_w = 0.0;      ///< vertical scale length (m)
  double sigma_u = 0.0;  ///< longitudinal RMS intensity (m/s)
  double sigma_v = 0.0;  ///< lateral RMS intensity (m/s)
  double sigma_w = 0.0;  ///< vertical RMS intensity (m/s)
};

// ---- scale lengths and intensities (src/env/turbulence_intensity.cpp) ---------------------------

/// Lowest height of the low-altitude formulas, 10 ft (m): below it the formulas are evaluated at
/// 10 ft (as JSBSim and MathWorks do).
inline constexpr double kTurbulenceMinHeight = 10.0 * kTurbulenceMetresPerFoot;
/// Top of the low-altitude model, 1000 ft (m).
inline constexpr double kTurbulenceLowAltitudeTop = 1000.0 * kTurbulenceMetresPerFoot;
/// Bottom of the medium/high-altitude model, 2000 ft (m).
inline constexpr double kTurbulenceHighAltitudeBottom = 2000.0 * kTurbulenceMetresPerFoot;
/// Medium/high-altitude scale length of the Dryden form, 1750 ft (m) (MIL-F-8785C 3.7.2.1).
inline constexpr double kDrydenHighAltitudeScaleLength = 1750.0 * kTurbulenceMetresPerFoot;
/// Medium/high-altitude scale length of the von Karman form, 2500 ft (m) (MIL-F-8785C 3.7.2.1).
inline constexpr double kVonKarmanHighAltitudeScaleLength = 2500.0 * kTurbulenceMetresPerFoot;

/// Wind speed at 20 ft W20 of a severity (m/s): 15, 30, 45 kt (MIL-F-8785C 3.7.2.3 / Fig. 11).
double calc_wind_speed_20ft(TurbulenceSeverity severity);

/// MIL-F-8785C Fig. 7 curve of a severity: 3 (light, PoE 1e-2), 4 (moderate, 1e-3), 6 (severe,
/// 1e-5).
int calc_exceedance_curve(TurbulenceSeverity severity);

/// Probability of exceedance of a MIL-F-8785C Fig. 7 curve 1..7: 2e-1, 1e-1, 1e-2, 1e-3, 1e-4,
/// 1e-5, 1e-6. Throws ConfigError for another curve number.
double calc_probability_of_exceedance(int curve);

/// Low-altitude scale lengths and intensities of MIL-F-8785C (3.7.2.3, Figs. 10-11), in the
/// 8785C convention (h and L in ft in the formulas):
///   L_w = h,  L_u = L_v = h / (0.177 + 0.000823 h)^1.2,
///   sigma_w = 0.1 W20,  sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4.
/// Valid for 10 ft <= h <= 1000 ft; h is clamped to [10 ft, 1000 ft] (at 1000 ft L = 1000 ft and
/// sigma_u = sigma_w = 0.1 W20).
/// @param h height above ground level (m)
/// @param W20 mean wind speed at 20 ft above ground (m/s)
TurbulenceScales calc_low_altitude_scales(double h, double W20);

/// Medium/high-altitude RMS intensity sigma_u = sigma_v = sigma_w (m/s, true airspeed) of
/// MIL-F-8785C Fig. 7 (the JSBSim FGWinds table, 500..80000 ft, curves 1..7): linear
/// interpolation in height between the tabulated heights 500, 1750, 3750, 7500, 15000, 25000, ...,
/// 75000, 80000 ft; below 500 ft the 500 ft value, above 80000 ft the 80000 ft value.
/// Throws ConfigError for a curve outside 1..7.
/// @param h height (m); the model uses it from 2000 ft up
/// @param curve probability-of-exceedance curve 1..7 (calc_exceedance_curve)
double calc_high_altitude_sigma(double h, int curve);

/// Scale lengths and intensities at any height for a severity, in the 8785C convention:
/// - h <= 1000 ft: calc_low_altitude_scales(h, W20(severity));
/// - h >= 2000 ft: L_u = L_v = L_w = 1750 ft (Dryden) or 2500 ft (von Karman),
///   sigma_u = sigma_v = sigma_w = calc_high_altitude_sigma(h, curve(severity));
/// - 1000 ft < h < 2000 ft: each L and each sigma linear in h between its value at 1000 ft and its
///   value at 2000 ft (an implementation choice: neither standard specifies this band).
/// @param h height above ground level (m)
TurbulenceScales calc_mil_scales(double h, TurbulenceSeverity severity, TurbulenceForm form);

/// The same scales in the MIL-HDBK-1797 convention: L_v / 2 and L_w / 2 (L_u and sigmas unchanged).
TurbulenceScales calc_scales_1797_from_8785c(const TurbulenceScales& scales_8785c);
/// The inverse of calc_scales_1797_from_8785c: 2 L_v and 2 L_w.
TurbulenceScales calc_scales_8785c_from_1797(const TurbulenceScales& scales_1797);

}  // namespace uavdyn
