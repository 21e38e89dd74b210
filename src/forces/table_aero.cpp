#include "uavdyn/forces/table_aero.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <utility>

#include "uavdyn/core/error.hpp"
#include "uavdyn/core/validate.hpp"
#include "uavdyn/frames/aero_frames.hpp"

namespace uavdyn {

namespace {

bool is_known(AeroVariable v) { return static_cast<int>(v) < kAeroVariableCount; }  // unsigned underlying type

// Order of the coefficient lists in TableAero::terms_.
enum Coefficient : std::size_t { kCD, kCY, kCL, kCl, kCm, kCn };

}  // namespace

std::string_view to_string(AeroVariable v) {
  switch (v) {
    case AeroVariable::alpha:
      return "alpha";
    case AeroVariable::beta:
      return "beta";
    case AeroVariable::mach:
      return "mach";
    case AeroVariable::elevator:
      return "elevator";
    case AeroVariable::aileron:
      return "aileron";
    case AeroVariable::rudder:
      return "rudder";
    case AeroVariable::flaps:
      return "flaps";
  }
  return "unknown";
}

std::string_view to_string(AeroForceAxes a) {
  switch (a) {
    case AeroForceAxes::wind:
      return "wind";
    case AeroForceAxes::stability:
      return "stability";
  }
  return "unknown";
}

void AeroTableParams::validate(const std::string& prefix) const {
  table.validate(prefix);
  if (variables.size() != table.breakpoints.size()) {
    throw ConfigError(fmt::format("{}.variables: {} variables for {} breakpoint lists: must be one per dimension",
                                  prefix, variables.size(), table.breakpoints.size()));
  }
  for (std::size_t d = 0; d < variables.size(); ++d) {
    if (!is_known(variables[d])) {
      throw ConfigError(
          fmt::format("{}.variables[{}] = {}: must be alpha, beta, mach, elevator, aileron, rudder or flaps", prefix, d,
                      static_cast<int>(variables[d])));
    }
    for (std::size_t k = 0; k < d; ++k) {
      if (variables[k] == variables[d]) {
        throw ConfigError(
            fmt::format("{}.variables[{}] = {}: must not repeat variables[{}]", prefix, d, to_string(variables[d]), k));
      }
    }
  }
}

void TableAeroParams::validate(const std::string& prefix) const {
  if (force_axes != AeroForceAxes::wind && force_axes != AeroForceAxes::stability) {
    throw ConfigError(
        fmt::format("{}.force_axes = {}: must be wind or stability", prefix, static_cast<int>(force_axes)));
  }
  const std::pair<const char*, const std::vector<AeroTableParams>*> lists[] = {
      {"C_D", &C_D}, {"C_Y", &C_Y}, {"C_L", &C_L}, {"C_ell", &C_ell}, {"C_m", &C_m}, {"C_n", &C_n}};
  for (const auto& [key, list] : lists) {
    for (std::size_t i = 0; i < list->size(); ++i) {
      (*list)[i].validate(fmt::format("{}.{}[{}]", prefix, key, i));
    }
  }
  const std::pair<const char*, double> damping[] = {{"C_D_q", C_D_q}, {"C_Y_p", C_Y_p},     {"C_Y_r", C_Y_r},
                                                    {"C_L_q", C_L_q}, {"C_ell_p", C_ell_p}, {"C_ell_r", C_ell_r},
                                                    {"C_m_q", C_m_q}, {"C_n_p", C_n_p},     {"C_n_r", C_n_r}};
  for (const auto& [key, value] : damping) {
    require_finite(value, prefix + "." + key);
  }
  require_positive(damping_min_airspeed, prefix + ".damping_min_airspeed_mps");
  if (!p_BoP_B.allFinite()) {
    throw ConfigError(fmt::format("{}.reference_point_m = ({}, {}, {}): every component must be finite", prefix,
                                  p_BoP_B.x(), p_BoP_B.y(), p_BoP_B.z()));
  }
}

TableAero::TableAero(const TableAeroParams& params, const ReferenceGeometry& geometry)
    : force_axes_(params.force_axes),
      C_D_q_(params.C_D_q),
      C_Y_p_(params.C_Y_p),
      C_Y_r_(params.C_Y_r),
      C_L_q_(params.C_L_q),
      C_ell_p_(params.C_ell_p),
      C_ell_r_(params.C_ell_r),
      C_m_q_(params.C_m_q),
      C_n_p_(params.C_n_p),
      C_n_r_(params.C_n_r),
      damping_min_airspeed_(params.damping_min_airspeed),
      p_BoP_B_(params.p_BoP_B),
      geo_(geometry) {
  const std::string prefix = "vehicle.aerodynamics";
  params.validate(prefix);
  geo_.validate();
  const std::pair<const char*, const std::vector<AeroTableParams>*> lists[] = {
      {"C_D", &params.C_D},     {"C_Y", &params.C_Y}, {"C_L", &params.C_L},
      {"C_ell", &params.C_ell}, {"C_m", &params.C_m}, {"C_n", &params.C_n}};
  for (std::size_t k = 0; k < terms_.size(); ++k) {
    const auto& [key, list] = lists[k];
    terms_[k].reserve(list->size());
    for (std::size_t i = 0; i < list->size(); ++i) {
      const AeroTableParams& t = (*list)[i];
      Term term{LookupTable(t.table, fmt::format("{}.{}[{}]", prefix, key, i)), {}, {}};
      for (std::size_t d = 0; d < t.variables.size(); ++d) {
        term.variable[d] = static_cast<std::uint8_t>(t.variables[d]);
        const std::vector<double>& bp = t.table.breakpoints[d];
        const auto same = [&](const Axis& a) { return a.variable == t.variables[d] && a.breakpoints == bp; };
        const auto found = std::find_if(axes_shared_.begin(), axes_shared_.end(), same);
        if (found != axes_shared_.end()) {
          term.axis[d] = static_cast<std::uint8_t>(found - axes_shared_.begin());
        } else if (axes_shared_.size() < kMaxSharedAxes) {
          term.axis[d] = static_cast<std::uint8_t>(axes_shared_.size());
          axes_shared_.push_back({t.variables[d], bp});
        } else {
          term.axis[d] = kOwnBracket;
        }
      }
      terms_[k].push_back(std::move(term));
    }
  }
}

double TableAero::sum_terms(const std::vector<Term>& terms, const std::array<double, kAeroVariableCount>& v,
                            const Brackets& shared) {
  double sum = 0.0;
  for (const Term& term : terms) {
    std::array<LookupTable::Bracket, LookupTable::kMaxDims> b;
    const int dims = term.table.dims();
    for (int d = 0; d < dims; ++d) {
      const auto k = static_cast<std::size_t>(d);
      b[k] = term.axis[k] == kOwnBracket ? term.table.calc_bracket(d, v[term.variable[k]]) : shared[term.axis[k]];
    }
    sum += term.table.calc_bracketed(std::span<const LookupTable::Bracket>(b.data(), static_cast<std::size_t>(dims)));
  }
  return sum;
}

AeroCoefficients TableAero::calc_coefficients(const FlightCondition& fc) const {
  const Deflections& d = fc.deflections;
  // Indexed by AeroVariable.
  const std::array<double, kAeroVariableCount> v = {fc.air.alpha, fc.air.beta, fc.mach, d.elevator,
                                                    d.aileron,    d.rudder,    d.flaps};
  Brackets shared;
  for (std::size_t i = 0; i < axes_shared_.size(); ++i) {
    const Axis& a = axes_shared_[i];
    shared[i] = LookupTable::calc_bracket(a.breakpoints, v[static_cast<std::size_t>(a.variable)]);
  }
  const double V = std::max(fc.air.airspeed, damping_min_airspeed_);
  const double b = geo_.span, c = geo_.chord;
  const Vec3& w = fc.w_AB_B;
  const double ph = w.x() * b / (2.0 * V), qh = w.y() * c / (2.0 * V), rh = w.z() * b / (2.0 * V);
  AeroCoefficients k;
  k.C_D = sum_terms(terms_[kCD], v, shared) + C_D_q_ * qh;
  k.C_Y = sum_terms(terms_[kCY], v, shared) + C_Y_p_ * ph + C_Y_r_ * rh;
  k.C_L = sum_terms(terms_[kCL], v, shared) + C_L_q_ * qh;
  k.C_ell = sum_terms(terms_[kCl], v, shared) + C_ell_p_ * ph + C_ell_r_ * rh;
  k.C_m = sum_terms(terms_[kCm], v, shared) + C_m_q_ * qh;
  k.C_n = sum_terms(terms_[kCn], v, shared) + C_n_p_ * ph + C_n_r_ * rh;
  return k;
}

Wrench TableAero::calc_wrench(const FlightCondition& fc, const Controls& u, const StateVector& x) const {
  (void)u, (void)x;
  const AeroCoefficients k = calc_coefficients(fc);
  const double qS = fc.qbar * geo_.area;
  const AirData& a = fc.air;
  Wrench F_P_B;
  if (force_axes_ == AeroForceAxes::stability) {
    F_P_B = calc_stability_axes_wrench(k, qS, geo_.span, geo_.chord, a.cos_alpha, a.sin_alpha);
  } else {
    const Vec3 F_W(-k.C_D * qS, k.C_Y * qS, -k.C_L * qS);
    F_P_B.F_B = calc_R_WB(a.cos_alpha, a.sin_alpha, a.cos_beta, a.sin_beta).transpose() * F_W;
    F_P_B.M_B = Vec3(qS * geo_.span * k.C_ell, qS * geo_.chord * k.C_m, qS * geo_.span * k.C_n);
  }
  shift_to_cg(F_P_B, p_BoP_B_);  // now about Bo
  return F_P_B;
}

}  // namespace uavdyn
