#pragma once
/// @file
/// Continuous atmospheric turbulence: the Dryden and von Karman models of MIL-F-8785C (5 Nov 1980,
/// sec. 3.7) and MIL-HDBK-1797 (19 Dec 1997, and 1797B), as shaping filters driven by white noise.
///
/// Contents:
/// - scale lengths and intensities against height: the low-altitude model (W20, h < 1000 ft),
///   the medium/high-altitude model (probability of exceedance, MIL-F-8785C Fig. 7, h > 2000 ft),
///   a linear blend between (an implementation choice), or sigma and L given directly;
/// - the one-sided spectra Phi_u, Phi_v, Phi_w, Phi_p, Phi_q, Phi_r of both forms, written as each
///   document writes them (8785C with L_v, L_w; 1797 with 2 L_v, 2 L_w);
/// - the MIL shaping filters H(s) (as the documents and MathWorks write them, normalised for noise
///   of intensity pi) and the von Karman rational approximations;
/// - `TurbulenceModel`: the filters as a state-space system driven by UNIT-intensity white noise,
///   for the flight model to integrate (allocation-free state derivative and gust output);
/// - `TurbulenceNoise`: the seeded noise source (one stream per run) and `calc_run_seed`.
///
/// Equations, normalisation, sources and the [R] items that were checked: docs/models.md,
/// "Turbulence (Dryden and von Karman)".
///
/// Units: SI inside (m, m/s, rad/m, rad/s). The standards' altitude formulas are in ft; they are
/// evaluated in ft and converted here. Omega is the spatial frequency (rad/m), omega = Omega V the
/// temporal one (rad/s).

#include <array>
#include <complex>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "uavdyn/math/types.hpp"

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

// ---- spectra and MIL transfer functions (turbulence_dryden.cpp, turbulence_von_karman.cpp) ------

/// One-sided Dryden spectrum Phi(Omega) of a component, as the chosen document writes it
/// (integral over Omega from 0 to infinity = variance). u, v, w in (m/s)^2 per (rad/m); p, q, r in
/// (rad/s)^2 per (rad/m). MIL-F-8785C (lengths of its convention):
///   Phi_u = sigma_u^2 (2 L_u / pi) / (1 + (L_u Omega)^2)
///   Phi_v = sigma_v^2 (L_v / pi) (1 + 3 (L_v Omega)^2) / (1 + (L_v Omega)^2)^2   (w alike)
///   Phi_p = (sigma_w^2 / L_w) 0.8 (pi L_w / (4 b))^(1/3) / (1 + (4 b Omega / pi)^2)
///   Phi_q = Omega^2 / (1 + (4 b Omega / pi)^2) Phi_w,   Phi_r = Omega^2 / (1 + (3 b Omega / pi)^2) Phi_v
/// MIL-HDBK-1797: the same with L_v -> 2 L_v, L_w -> 2 L_w written out:
///   Phi_v = sigma_v^2 (2 L_v / pi) (1 + 12 (L_v Omega)^2) / (1 + 4 (L_v Omega)^2)^2   (w alike)
///   Phi_p = (sigma_w^2 / (2 L_w)) 0.8 (2 pi L_w / (4 b))^(1/3) / (1 + (4 b Omega / pi)^2).
/// @param Omega spatial frequency (rad/m), >= 0
/// @param wingspan b (m), for p, q, r
double calc_dryden_spectrum(TurbulenceAxis axis, double Omega, const TurbulenceScales& scales, double wingspan,
                            ScaleLengthConvention convention = ScaleLengthConvention::mil_f_8785c);

/// One-sided von Karman spectrum Phi(Omega), as the chosen document writes it. MIL-F-8785C:
///   Phi_u = sigma_u^2 (2 L_u / pi) / (1 + (1.339 L_u Omega)^2)^(5/6)
///   Phi_v = sigma_v^2 (L_v / pi) (1 + 8/3 (1.339 L_v Omega)^2) / (1 + (1.339 L_v Omega)^2)^(11/6)
///   Phi_p, Phi_q, Phi_r: the Dryden forms with the von Karman Phi_w, Phi_v.
/// MIL-HDBK-1797: Phi_v = sigma_v^2 (2 L_v / pi) (1 + 8/3 (2.678 L_v Omega)^2)
///   / (1 + (2.678 L_v Omega)^2)^(11/6) (w alike), Phi_p as in calc_dryden_spectrum.
/// 1.339 = sqrt(pi) Gamma(1/3) / (pi Gamma(5/6)) rounded (1.33899) makes the integral sigma^2.
double calc_von_karman_spectrum(TurbulenceAxis axis, double Omega, const TurbulenceScales& scales, double wingspan,
                                ScaleLengthConvention convention = ScaleLengthConvention::mil_f_8785c);

/// RMS angular rate sigma_p (rad/s) of the MIL-F-8785C p spectrum (the integral of Phi_p):
///   sigma_p^2 = (sigma_w^2 / L_w) 0.8 (pi L_w / (4 b))^(1/3) pi^2 / (8 b)   (8785C L_w).
double calc_sigma_p(double sigma_w, double L_w, double wingspan);

/// The MIL Dryden shaping filter H(s) of a component as MIL-F-8785C / MIL-HDBK-1797 and the
/// MathWorks "Dryden Wind Turbulence Model (Continuous)" write it, with the mean airspeed V:
///   H_u = sigma_u sqrt(2 L_u / (pi V)) / (1 + (L_u / V) s)
///   H_v = sigma_v sqrt(L_v / (pi V)) (1 + sqrt(3) (L_v / V) s) / (1 + (L_v / V) s)^2   (8785C; w alike)
///   H_v = sigma_v sqrt(2 L_v / (pi V)) (1 + 2 sqrt(3) (L_v / V) s) / (1 + 2 (L_v / V) s)^2   (1797)
///   H_p = sigma_w sqrt(0.8 / V) (pi / (4 b))^(1/6) / (L_w^(1/3) (1 + (4 b / (pi V)) s))  (1797: (2 L_w)^(1/3))
///   H_q = -(s / V) / (1 + (4 b / (pi V)) s) H_w,   H_r = +(s / V) / (1 + (3 b / (pi V)) s) H_v.
/// NORMALISATION: |H(j omega)|^2 = Phi(omega / V) / V, so these filters give the variance sigma^2
/// when driven by white noise of ONE-SIDED PSD 1 (E[n(t) n(t + tau)] = pi delta(tau)). The
/// TurbulenceModel filters are sqrt(pi) H, for unit-intensity noise. Signs of q and r: see
/// TurbulenceModel::calc_gust.
/// @param s Laplace variable (rad/s)
/// @param V mean airspeed (m/s), > 0
std::complex<double> calc_dryden_transfer_function(
    TurbulenceAxis axis, std::complex<double> s, double V, const TurbulenceScales& scales, double wingspan,
    ScaleLengthConvention convention = ScaleLengthConvention::mil_f_8785c);

/// The rational approximations of the von Karman filters of the MathWorks "Von Karman Wind
/// Turbulence Model (Continuous)" (1797 convention as written there; 8785C: 2 L_v -> L_v):
///   H_u = sigma_u sqrt(2 L_u / (pi V)) (1 + 0.25 (L_u / V) s)
///         / (1 + 1.357 (L_u / V) s + 0.1987 (L_u / V)^2 s^2)
///   H_v = sigma_v sqrt(2 L_v / (pi V)) (1 + 2.7478 (2 L_v / V) s + 0.3398 (2 L_v / V)^2 s^2)
///         / (1 + 2.9958 (2 L_v / V) s + 1.9754 (2 L_v / V)^2 s^2 + 0.1539 (2 L_v / V)^3 s^3)
///   H_w alike, H_p as in the Dryden form, H_q and H_r from these H_w, H_v.
/// Same normalisation as calc_dryden_transfer_function. |H|^2 V / Phi_vK is within -3.3 %/+2.8 %
/// (u) and -4.5 %/+1.5 % (v, w) of 1 for L Omega <= 10 (8785C L); the fall-off is Omega^-2 instead
/// of Omega^-5/3 above, so the filter variance is 0.969 sigma_u^2 and 0.962 sigma_v^2.
std::complex<double> calc_von_karman_transfer_function(
    TurbulenceAxis axis, std::complex<double> s, double V, const TurbulenceScales& scales, double wingspan,
    ScaleLengthConvention convention = ScaleLengthConvention::mil_f_8785c);

// ---- the model that a flight model integrates (turbulence_model.cpp) ----------------------------

/// Below this mean airspeed (m/s) the filters use it instead: the frozen-field model has no meaning
/// near V = 0, and this keeps the derivative finite for an aircraft at rest.
inline constexpr double kTurbulenceMinAirspeed = 1.0;

/// Parameters of the continuous turbulence. Config keys in parentheses.
struct TurbulenceParams {
  TurbulenceForm form = TurbulenceForm::dryden;  ///< (form: dryden | von_karman)
  /// (source: mil_altitude | direct)
  TurbulenceIntensitySource source = TurbulenceIntensitySource::mil_altitude;
  /// Severity of the mil_altitude source (severity: light | moderate | severe).
  TurbulenceSeverity severity = TurbulenceSeverity::light;
  /// Wingspan b (m) of the p, q, r filters (wingspan_m); default: the Aerosonde of Beard & McLain.
  double wingspan = 2.8956;
  /// How `direct`.L_v and .L_w are to be read (convention: mil_f_8785c | mil_hdbk_1797).
  ScaleLengthConvention convention = ScaleLengthConvention::mil_f_8785c;
  /// sigma and L of the direct source (direct.L_u_m, direct.L_v_m, direct.L_w_m,
  /// direct.sigma_u_mps, direct.sigma_v_mps, direct.sigma_w_mps); unused by mil_altitude.
  TurbulenceScales direct{};

  /// Throws ConfigError naming `prefix`.<key>, the value and the rule: enums in range; wingspan
  /// finite and > 0; for the direct source every L finite and > 0 and every sigma finite and >= 0.
  void validate(const std::string& prefix = "turbulence") const;
};

/// Linear and angular gust velocity of the turbulence, in body axes.
struct Gust {
  /// Gust velocity of the air (u_g, v_g, w_g) (m/s, expressed in B); the air-relative velocity
  /// is v_AB_B = v_NB_B - R_BN v_NA_N - gust.v_B.
  Vec3 v_B = Vec3::Zero();
  /// Gust angular rates (p_g, q_g, r_g) (rad/s, expressed in B); the air-relative rates are
  /// w_AB_B = w_NB_B - gust.w_B.
  Vec3 w_B = Vec3::Zero();
};

/// A linear state-space system x' = A x + B n, y = C x of the turbulence filters at one (V, h):
/// n = the 6 noise inputs (unit intensity), y = (u_g, v_g, w_g, p_g, q_g, r_g).
struct TurbulenceStateSpace {
  Eigen::MatrixXd A;  ///< state_count x state_count (1/s)
  Eigen::MatrixXd B;  ///< state_count x 6
  Eigen::MatrixXd C;  ///< 6 x state_count
};

/// The continuous turbulence as shaping filters driven by unit-intensity white noise, for a flight
/// model to integrate as extra states. Built once from validated parameters, immutable.
///
/// Frozen field: the aircraft flies at the mean airspeed V through a field that does not change in
/// time, so a spatial frequency Omega is seen at omega = Omega V. V is the MEAN airspeed (never an
/// airspeed that already contains the gust). Each filter equals sqrt(pi) times the MIL filter
/// (calc_dryden_transfer_function / calc_von_karman_transfer_function), so that white noise of
/// unit intensity (E[n(t) n(t + tau)] = delta(tau); in a fixed-step run, samples of variance 1/h
/// held over the step of length h, TurbulenceNoise::draw) gives the variances sigma^2.
///
/// Realisation (docs/models.md): each of u, v, w is a cascade of first-order lags in the time
/// T = L / V (8785C lengths), x1' = (sigma sqrt(k T) n - x1) / (tau_1 T),
/// x_i' = (x_(i-1) - x_i) / (tau_i T), output sum_i c_i x_i (k = 2 for u, 1 for v, w). The state
/// statistics do not depend on V, and sigma enters at the input, so V and h may vary during a run.
/// p is a first-order lag of time 4 b / (pi V) driven by its own noise; q and r are first-order
/// lags (4 b / (pi V), 3 b / (pi V)) of w_g and v_g.
///
/// State layout (state_names()): Dryden 8 states
///   turb_u_1, turb_v_1, turb_v_2, turb_w_1, turb_w_2, turb_p_1, turb_q_1, turb_r_1;
/// von Karman 11 states: turb_u_1..2, turb_v_1..3, turb_w_1..3, turb_p_1, turb_q_1, turb_r_1.
/// Units: m/s for the u, v, w, q, r states (turb_q_1 is a lagged w_g, turb_r_1 a lagged v_g),
/// rad/s for turb_p_1. Start them at 0 (or at a draw from the stationary covariance).
/// Noise inputs: noise[0..3] drive u, v, w, p; noise[4] and noise[5] are not used by these
/// forms (q and r follow from the w and v fields) and are kept so that every form draws the same
/// stream layout.
class TurbulenceModel {
 public:
  /// Largest state_count() of any form.
  static constexpr int kMaxStateCount = 11;

  /// Validates `params` (throws ConfigError).
  explicit TurbulenceModel(const TurbulenceParams& params = {});

  /// Number of filter states (8 Dryden, 11 von Karman).
  int state_count() const { return state_count_; }
  /// Names of the states in layout order ("turb_u_1", ...). Allocates; for logs and setup.
  std::vector<std::string> state_names() const;

  /// The filters' coefficients at one mean airspeed and height: what the state derivative needs
  /// of (V_mean, h), so that a fixed-step simulation can hold them over a step with the noise.
  struct Coefficients {
    std::array<double, kMaxStateCount> rate{};  ///< 1 / (tau_i T) of each cascade state; 1/tau of p, q, r (1/s)
    std::array<double, 3> input_gain{};         ///< sigma sqrt(k T) of u, v, w (m/s per unit noise, sqrt(s))
    double gain_p = 0.0;                        ///< H_p gain (rad/s per unit noise, sqrt(s))
  };
  /// Coefficients at the mean airspeed V_mean (raised to kTurbulenceMinAirspeed) and height h.
  Coefficients calc_coefficients(double V_mean, double h) const;

  /// Derivative of the filter states. No allocation.
  /// @param x_turb the state_count() filter states
  /// @param noise white-noise samples of unit intensity (variance 1/h over a fixed step h)
  /// @param V_mean mean airspeed (m/s); values below kTurbulenceMinAirspeed are raised to it
  /// @param h height above ground level (m) for the mil_altitude source (unused by direct)
  /// @param xdot_turb output, state_count() values (units of the state per s)
  void calc_state_derivative(const double* x_turb, const std::array<double, 6>& noise, double V_mean, double h,
                             double* xdot_turb) const;

  /// Gust velocity and angular rates in body axes from the filter states. No allocation.
  /// The filters give the components along the flight path (u), to the right (v) and down (w);
  /// they are reported as x, y, z of B, exact for the isotropic medium/high-altitude model and the
  /// usual approximation at low altitude, where MIL-F-8785C defines u along the mean wind and w
  /// vertical (a caller that wants those axes rotates the result).
  /// Rates, defined so that w_AB_B = w_NB_B - w_B: p_g = dw_g/dy, q_g = -dw_g/dx,
  /// r_g = +dv_g/dx (the rotation of a rigid air mass with the same velocity gradients), i.e.
  /// H_q = -(s/V) / (1 + 4 b s / (pi V)) H_w and H_r = +(s/V) / (1 + 3 b s / (pi V)) H_v.
  /// With this realisation the output does not depend on V_mean or h; they stay in the interface
  /// for forms that need them.
  Gust calc_gust(const double* x_turb, double V_mean, double h) const;

  /// calc_gust and calc_state_derivative in one pass over the states, with the coefficients given
  /// (the derivative evaluation's form; with calc_coefficients(V_mean, h), the same results as
  /// the two calls).
  Gust calc_gust_and_state_derivative(const double* x_turb, const std::array<double, 6>& noise, const Coefficients& k,
                                      double* xdot_turb) const;

  /// Scale lengths (8785C convention) and intensities the filters use at height h (m).
  TurbulenceScales calc_scales(double h) const;

  /// The filters as matrices at (V_mean, h), for analysis (frequency response, covariance,
  /// linearisation): calc_state_derivative(x, n) = A x + B n and calc_gust = C x. Allocates.
  TurbulenceStateSpace calc_state_space(double V_mean, double h) const;

  const TurbulenceParams& params() const { return params_; }

 private:
  /// One filter of u, v or w in the dimensionless time S = T s (T = L / V): a cascade of `order`
  /// first-order lags 1 / (1 + tau_i S), output sum c_i x_i, input gain sigma sqrt(k T).
  struct Cascade {
    int order = 0;
    std::array<double, 3> tau{};
    std::array<double, 3> c{};
    double k = 0.0;
    std::array<double, 3> inv_tau{};  // 1 / tau_i, set by the constructor (last: make_cascades' initializers)
  };
  static std::array<Cascade, 3> make_cascades(TurbulenceForm form);
  /// Filter outputs u_g, v_g, w_g: each cascade's sum c_i x_i.
  std::array<double, 3> calc_outputs(const double* x_turb) const;
  Gust make_gust(const double* x_turb, const std::array<double, 3>& y) const;
  void calc_rates(const double* x_turb, const std::array<double, 3>& y, const std::array<double, 6>& noise,
                  const Coefficients& k, double* xdot_turb) const;

  TurbulenceParams params_;
  TurbulenceScales direct_8785c_{};    // the direct scales in the 8785C convention
  std::array<Cascade, 3> cascades_{};  // u, v, w
  std::array<int, 6> offset_{};        // first state of u, v, w, p, q, r
  std::array<double, kMaxStateCount> output_weight_{};  // c_i of each cascade state, in state order
  int state_count_ = 0;
  double p_gain_ = 0.0;  // sqrt(pi) sqrt(0.8) (pi / (4 b))^(1/6): H_p gain without sigma_w, V, L_w
  double pi_over_4b_ = 0.0;  // pi / (4 b) (1/m): 1 / tau_p = 1 / tau_q = pi V / (4 b)
  double pi_over_3b_ = 0.0;  // pi / (3 b) (1/m): 1 / tau_r = pi V / (3 b)
};

// ---- noise (turbulence_noise.cpp) --------------------------------------------------------------

/// Seed of run `run_index` of a set of runs with one base seed: the (run_index + 1)-th output of
/// SplitMix64 started at `base_seed` (Steele, Lea & Flood 2014; Vigna's splitmix64.c):
///   z = base_seed + (run_index + 1) * 0x9E3779B97F4A7C15 (mod 2^64),
///   z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9; z = (z ^ (z >> 27)) * 0x94D049BB133111EB;
///   return z ^ (z >> 31).
/// Distinct run indexes of one base give distinct, well-mixed seeds; the result depends on
/// nothing else, so a run reproduces whatever other runs exist.
std::uint64_t calc_run_seed(std::uint64_t base_seed, std::uint64_t run_index);

/// White-noise source of one run: std::mt19937_64 seeded explicitly, std::normal_distribution.
/// Owned by the caller (one per run); not thread-safe, not shared.
/// Reproducibility: the same seed gives the same samples bit for bit with the same standard library
/// (mt19937_64 is fully specified by the C++ standard; normal_distribution is the library's,
/// libstdc++ uses the Marsaglia polar method).
class TurbulenceNoise {
 public:
  /// A stream seeded with `seed` (the engine is constructed as std::mt19937_64(seed)).
  explicit TurbulenceNoise(std::uint64_t seed);

  /// Six independent N(0, 1/h) samples: the unit-intensity white noise held over a step of length
  /// h (s), h > 0. Always six, whatever the model uses, so the stream layout is fixed.
  std::array<double, 6> draw(double h);

  /// The seed the stream was started with.
  std::uint64_t seed() const { return seed_; }

 private:
  std::uint64_t seed_;
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace uavdyn
