#include "uavdyn/forces/beard_mclain_aero.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <utility>

#include "uavdyn/core/error.hpp"
#include "uavdyn/core/validate.hpp"

namespace uavdyn {

namespace {

/// Logistic function 1 / (1 + e^-x): exp overflows to inf for x < -709, which gives 0, never NaN.
double logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }

/// Largest M alpha0 for the one-exponential sigma: e^-350 = 1e-152 keeps E0 and E0 g well inside
/// the normal range.
constexpr double kSingleExpLimit = 350.0;

}  // namespace

std::string_view to_string(BeardMcLainDragModel m) {
  switch (m) {
    case BeardMcLainDragModel::quadratic_polar:
      return "quadratic_polar";
    case BeardMcLainDragModel::linear:
      return "linear";
  }
  return "unknown";
}

void BeardMcLainAeroParams::validate(const std::string& prefix) const {
  const std::pair<const char*, double> coefficients[] = {{"C_L_0", C_L_0},
                                                         {"C_L_alpha", C_L_alpha},
                                                         {"C_L_q", C_L_q},
                                                         {"C_L_delta_e", C_L_delta_e},
                                                         {"C_D_0", C_D_0},
                                                         {"C_D_alpha", C_D_alpha},
                                                         {"C_D_p", C_D_p},
                                                         {"C_D_q", C_D_q},
                                                         {"C_D_delta_e", C_D_delta_e},
                                                         {"C_m_0", C_m_0},
                                                         {"C_m_alpha", C_m_alpha},
                                                         {"C_m_q", C_m_q},
                                                         {"C_m_delta_e", C_m_delta_e},
                                                         {"C_Y_0", C_Y_0},
                                                         {"C_Y_beta", C_Y_beta},
                                                         {"C_Y_p", C_Y_p},
                                                         {"C_Y_r", C_Y_r},
                                                         {"C_Y_delta_a", C_Y_delta_a},
                                                         {"C_Y_delta_r", C_Y_delta_r},
                                                         {"C_ell_0", C_ell_0},
                                                         {"C_ell_beta", C_ell_beta},
                                                         {"C_ell_p", C_ell_p},
                                                         {"C_ell_r", C_ell_r},
                                                         {"C_ell_delta_a", C_ell_delta_a},
                                                         {"C_ell_delta_r", C_ell_delta_r},
                                                         {"C_n_0", C_n_0},
                                                         {"C_n_beta", C_n_beta},
                                                         {"C_n_p", C_n_p},
                                                         {"C_n_r", C_n_r},
                                                         {"C_n_delta_a", C_n_delta_a},
                                                         {"C_n_delta_r", C_n_delta_r}};
  for (const auto& [key, value] : coefficients) {
    require_finite(value, prefix + "." + key);
  }
  require_positive(M, prefix + ".M");
  if (!(std::isfinite(alpha0) && alpha0 > 0.0 && alpha0 < kPi / 2)) {
    throw ConfigError(fmt::format("{}.alpha0 = {}: must be finite and in (0, pi/2) rad", prefix, alpha0));
  }
  require_positive(e, prefix + ".e");
  if (drag_model != BeardMcLainDragModel::quadratic_polar && drag_model != BeardMcLainDragModel::linear) {
    throw ConfigError(
        fmt::format("{}.drag_model = {}: must be quadratic_polar or linear", prefix, static_cast<int>(drag_model)));
  }
  require_positive(damping_min_airspeed, prefix + ".damping_min_airspeed_mps");
  if (!p_BoP_B.allFinite()) {
    throw ConfigError(fmt::format("{}.reference_point_m = ({}, {}, {}): every component must be finite", prefix,
                                  p_BoP_B.x(), p_BoP_B.y(), p_BoP_B.z()));
  }
}

BeardMcLainAeroParams aerosonde_mavsim2020() {
  BeardMcLainAeroParams p;
  p.C_L_0 = 0.23, p.C_L_alpha = 5.61, p.C_L_q = 7.95, p.C_L_delta_e = 0.13;
  p.C_D_0 = 0.043, p.C_D_alpha = 0.03, p.C_D_p = 0.0, p.C_D_q = 0.0, p.C_D_delta_e = 0.0135;
  p.C_m_0 = 0.0135, p.C_m_alpha = -2.74, p.C_m_q = -38.21, p.C_m_delta_e = -0.99;
  p.M = 50.0, p.alpha0 = 0.47, p.e = 0.9;
  p.C_Y_0 = 0.0, p.C_Y_beta = -0.98, p.C_Y_p = 0.0, p.C_Y_r = 0.0, p.C_Y_delta_a = 0.075, p.C_Y_delta_r = 0.19;
  p.C_ell_0 = 0.0, p.C_ell_beta = -0.13, p.C_ell_p = -0.51, p.C_ell_r = 0.25, p.C_ell_delta_a = 0.17,
  p.C_ell_delta_r = 0.0024;
  p.C_n_0 = 0.0, p.C_n_beta = 0.073, p.C_n_p = 0.069, p.C_n_r = -0.095, p.C_n_delta_a = -0.011, p.C_n_delta_r = -0.069;
  p.drag_model = BeardMcLainDragModel::quadratic_polar;
  return p;
}

BeardMcLainAeroParams aerosonde_book2012() {
  BeardMcLainAeroParams p;
  p.C_L_0 = 0.28, p.C_L_alpha = 3.45, p.C_L_q = 0.0, p.C_L_delta_e = -0.36;
  p.C_D_0 = 0.03, p.C_D_alpha = 0.3, p.C_D_p = 0.0437, p.C_D_q = 0.0, p.C_D_delta_e = 0.0;
  p.C_m_0 = -0.02338, p.C_m_alpha = -0.38, p.C_m_q = -3.6, p.C_m_delta_e = -0.5;
  p.M = 50.0, p.alpha0 = 0.4712, p.e = 0.9;
  p.C_Y_0 = 0.0, p.C_Y_beta = -0.98, p.C_Y_p = 0.0, p.C_Y_r = 0.0, p.C_Y_delta_a = 0.0, p.C_Y_delta_r = -0.17;
  p.C_ell_0 = 0.0, p.C_ell_beta = -0.12, p.C_ell_p = -0.26, p.C_ell_r = 0.14, p.C_ell_delta_a = 0.08,
  p.C_ell_delta_r = 0.105;
  p.C_n_0 = 0.0, p.C_n_beta = 0.25, p.C_n_p = 0.022, p.C_n_r = -0.35, p.C_n_delta_a = 0.06, p.C_n_delta_r = -0.032;
  p.drag_model = BeardMcLainDragModel::quadratic_polar;
  return p;
}

ReferenceGeometry aerosonde_geometry() { return ReferenceGeometry{0.55, 2.8956, 0.18994}; }

BeardMcLainAero::BeardMcLainAero(const BeardMcLainAeroParams& params, const ReferenceGeometry& geometry)
    : p_(params), geo_(geometry) {
  p_.validate();
  geo_.validate();
  const double aspect_ratio = geo_.span * geo_.span / geo_.area;
  k_induced_ = 1.0 / (kPi * p_.e * aspect_ratio);
  exp_minus_M_alpha0_ = std::exp(-p_.M * p_.alpha0);
}

double BeardMcLainAero::calc_sigma(double alpha) const {
  // (1 + A + B) / ((1 + A)(1 + B)) = 1 - AB / ((1 + A)(1 + B)) with A = e^-M(a-a0), B = e^M(a+a0),
  // and A / (1 + A) = s(M (a0 - a)), B / (1 + B) = s(M (a0 + a)). The product is even in alpha;
  // with g = e^(-M |a|) <= 1: s(M (a0 + |a|)) = 1 / (1 + E0 g), s(M (a0 - |a|)) = g / (g + E0).
  // E0 is a normal number when M a0 < kSingleExpLimit; beyond, the two logistics (no cancellation).
  if (!(p_.M * p_.alpha0 < kSingleExpLimit)) {
    return 1.0 - logistic(p_.M * (p_.alpha0 - alpha)) * logistic(p_.M * (p_.alpha0 + alpha));
  }
  const double g = std::exp(-p_.M * std::abs(alpha));
  const double E0 = exp_minus_M_alpha0_;
  return 1.0 - g / ((1.0 + E0 * g) * (g + E0));
}

double BeardMcLainAero::lift_static(double alpha, double sin_alpha, double cos_alpha) const {
  const double sigma = calc_sigma(alpha);
  const double linear = p_.C_L_0 + p_.C_L_alpha * alpha;
  const double flat_plate = 2.0 * std::copysign(1.0, alpha) * sin_alpha * sin_alpha * cos_alpha;
  return (1.0 - sigma) * linear + sigma * flat_plate;
}

double BeardMcLainAero::calc_CL_alpha(double alpha) const {
  return lift_static(alpha, std::sin(alpha), std::cos(alpha));
}

double BeardMcLainAero::calc_CD_alpha(double alpha) const {
  if (p_.drag_model == BeardMcLainDragModel::linear) {
    return p_.C_D_0 + p_.C_D_alpha * alpha;
  }
  const double linear_lift = p_.C_L_0 + p_.C_L_alpha * alpha;
  return p_.C_D_p + linear_lift * linear_lift * k_induced_;
}

AeroCoefficients BeardMcLainAero::calc_coefficients(const FlightCondition& fc) const {
  const AirData& a = fc.air;
  const Deflections& d = fc.deflections;
  const double V = std::max(a.airspeed, p_.damping_min_airspeed);
  const double b = geo_.span, c = geo_.chord;
  const Vec3& w = fc.w_AB_B;
  const double half_inv_V = 0.5 / V;  // one division for p b / (2 V), q c / (2 V), r b / (2 V)
  const double ph = w.x() * b * half_inv_V, qh = w.y() * c * half_inv_V, rh = w.z() * b * half_inv_V;
  const double de = d.elevator, da = d.aileron, dr = d.rudder;
  AeroCoefficients k;
  k.C_L = lift_static(a.alpha, a.sin_alpha, a.cos_alpha) + p_.C_L_q * qh + p_.C_L_delta_e * de;
  k.C_D = calc_CD_alpha(a.alpha) + p_.C_D_q * qh + p_.C_D_delta_e * de;
  k.C_m = p_.C_m_0 + p_.C_m_alpha * a.alpha + p_.C_m_q * qh + p_.C_m_delta_e * de;
  k.C_Y = p_.C_Y_0 + p_.C_Y_beta * a.beta + p_.C_Y_p * ph + p_.C_Y_r * rh + p_.C_Y_delta_a * da + p_.C_Y_delta_r * dr;
  k.C_ell = p_.C_ell_0 + p_.C_ell_beta * a.beta + p_.C_ell_p * ph + p_.C_ell_r * rh + p_.C_ell_delta_a * da +
            p_.C_ell_delta_r * dr;
  k.C_n = p_.C_n_0 + p_.C_n_beta * a.beta + p_.C_n_p * ph + p_.C_n_r * rh + p_.C_n_delta_a * da + p_.C_n_delta_r * dr;
  return k;
}

Wrench BeardMcLainAero::calc_wrench(const FlightCondition& fc, const Controls& u, const StateVector& x) const {
  (void)u, (void)x;
  const AeroCoefficients k = calc_coefficients(fc);
  Wrench w =
      calc_stability_axes_wrench(k, fc.qbar * geo_.area, geo_.span, geo_.chord, fc.air.cos_alpha, fc.air.sin_alpha);
  shift_to_cg(w, p_.p_BoP_B);
  return w;
}

}  // namespace uavdyn
