#pragma once
/// @file
/// Table-driven aerodynamics: each of C_D, C_Y, C_L, C_ell, C_m, C_n is a sum of gridded tables (1 to 4
/// dimensions over alpha, beta, Mach and control deflections, multilinear interpolation, clamped
/// at the ends of the grid) plus constant rate-damping derivatives. The usual form of wind-tunnel
/// and DATCOM data (e.g. Stevens, Lewis & Johnson, "Aircraft Control and Simulation", 3rd ed.,
/// app. A; the DAVE-ML gridded tables of NASA/TM-2015-218675). Equations: docs/models.md.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "uavdyn/forces/aero_coefficients.hpp"
#include "uavdyn/vocabulary/reference_geometry.hpp"
#include "uavdyn/forces/force_component.hpp"
#include "uavdyn/math/lookup_table.hpp"

namespace uavdyn {

/// An independent variable of a coefficient table, read from the flight condition.
enum class AeroVariable : std::uint8_t {
  alpha,     ///< angle of attack fc.air.alpha (rad)
  beta,      ///< sideslip fc.air.beta (rad)
  mach,      ///< Mach number fc.mach (-)
  elevator,  ///< effective elevator fc.deflections.elevator (rad)
  aileron,   ///< effective aileron fc.deflections.aileron (rad)
  rudder,    ///< effective rudder fc.deflections.rudder (rad)
  flaps,     ///< effective flaps fc.deflections.flaps (rad)
};
/// Number of AeroVariable enumerators.
inline constexpr int kAeroVariableCount = 7;
/// Name of a variable as written in a vehicle file ("alpha", "beta", "mach", "elevator", ...).
std::string_view to_string(AeroVariable v);

/// One table of a coefficient: its variables, one per dimension in order, and the grid.
/// Breakpoints are in the variable's unit (rad, or - for Mach); degrees exist only in files.
struct AeroTableParams {
  std::vector<AeroVariable> variables;  ///< one per dimension, no variable twice
  LookupTableParams table;              ///< breakpoints per dimension and values (row-major)

  /// Throws ConfigError naming `prefix` (e.g. "vehicle.aerodynamics.C_L[0]"): the table's rules
  /// (LookupTableParams::validate), then one variable per dimension, each a known enumerator and
  /// none repeated.
  void validate(const std::string& prefix) const;
};

/// Axes in which the force coefficients C_D, C_Y, C_L of the tables are defined.
enum class AeroForceAxes : std::uint8_t {
  /// Wind axes W: F_W = qbar S (-C_D, C_Y, -C_L), F_B = R_WB^T F_W (drag along the air-relative
  /// velocity, side force along y_W). As ConstantAero and DAVE-ML "wind" coefficients.
  wind,
  /// Stability axes S: F_S = qbar S (-C_D, C_Y, -C_L), F_B = R_SB^T F_S (drag opposite to the
  /// projection of the air-relative velocity on the plane of symmetry, side force along y_B).
  /// As Beard & McLain.
  stability,
};
/// "wind" or "stability".
std::string_view to_string(AeroForceAxes a);

/// Coefficients of the table model. Each coefficient is the sum of its tables (an empty list
/// contributes 0) plus its damping terms; the damping derivatives are per unit of the
/// non-dimensional rates p' = p b / (2 V'), q' = q c / (2 V'), r' = r b / (2 V') (1/rad).
struct TableAeroParams {
  AeroForceAxes force_axes = AeroForceAxes::wind;               ///< axes of C_D, C_Y, C_L; key force_axes
  std::vector<AeroTableParams> C_D, C_Y, C_L, C_ell, C_m, C_n;  ///< tables summed per coefficient
  double C_D_q = 0.0;                                           ///< drag per q' (1/rad)
  double C_Y_p = 0.0, C_Y_r = 0.0;                              ///< side force per p', r' (1/rad)
  double C_L_q = 0.0;                                           ///< lift per q' (1/rad)
  double C_ell_p = 0.0, C_ell_r = 0.0;                          ///< rolling moment per p', r' (1/rad)
  double C_m_q = 0.0;                                           ///< pitching moment per q' (1/rad)
  double C_n_p = 0.0, C_n_r = 0.0;                              ///< yawing moment per p', r' (1/rad)
  /// Floor V' of the airspeed in the non-dimensional rates (m/s); key damping_min_airspeed_mps.
  double damping_min_airspeed = 0.1524;
  Vec3 p_BoP_B = Vec3::Zero();  ///< moment reference point P from the CG, in B (m); key reference_point_m

  /// Throws ConfigError naming `prefix`.<key>: force_axes known; each table valid (named
  /// `prefix`.C_L[i] etc.); every damping derivative finite; the floor finite and > 0; the
  /// reference point finite.
  void validate(const std::string& prefix = "vehicle.aerodynamics") const;
};

/// The table model:
///
///   C_k = sum_j T_kj(x_j) + damping_k,   k in {C_D, C_Y, C_L, C_ell, C_m, C_n},
///   damping: C_D += C_D_q q', C_Y += C_Y_p p' + C_Y_r r', C_L += C_L_q q', C_ell += C_ell_p p' + C_ell_r r',
///            C_m += C_m_q q', C_n += C_n_p p' + C_n_r r',
///
/// with T_kj a LookupTable over its variables x_j (a subset of alpha, beta, Mach, the effective
/// deflections; values outside a table's grid are clamped to its ends), (p, q, r) = fc.w_AB_B and
/// V' = max(Va, floor). Forces in the chosen axes (wind: R_WB^T; stability:
/// calc_stability_axes_wrench), moments qbar S (b C_ell, c C_m, b C_n) about the body axes at P,
/// moved to Bo. At Va = 0, qbar = 0 and the wrench is 0.
/// Everything (tables, the variable of each dimension) is resolved at construction; calc_* look
/// nothing up by name and do not allocate.
class TableAero final : public ForceComponent {
 public:
  /// Validates both parameter sets (throws ConfigError) and builds the tables.
  TableAero(const TableAeroParams& params, const ReferenceGeometry& geometry);

  std::string_view name() const override { return "aero"; }

  /// The six coefficients at fc (C_D, C_Y, C_L in params.force_axes; moments about body axes at P).
  AeroCoefficients calc_coefficients(const FlightCondition& fc) const;
  /// Wrench about Bo, in B. Reads fc only (u and x unused). Does not allocate.
  Wrench calc_wrench(const FlightCondition& fc, const Controls& u, const StateVector& x) const override;

 private:
  /// Distinct (variable, breakpoint list) pairs are found at construction; each call brackets the
  /// argument of each once (tables on a common grid share them). Beyond kMaxSharedAxes distinct
  /// ones, a table dimension brackets its own argument.
  static constexpr std::size_t kMaxSharedAxes = 32;
  static constexpr std::uint8_t kOwnBracket = 0xFF;
  struct Axis {
    AeroVariable variable;
    std::vector<double> breakpoints;
  };
  struct Term {
    LookupTable table;
    std::array<std::uint8_t, LookupTable::kMaxDims> variable{};  // AeroVariable of each dimension
    std::array<std::uint8_t, LookupTable::kMaxDims> axis{};      // index in axes_shared_, or kOwnBracket
  };
  using Brackets = std::array<LookupTable::Bracket, kMaxSharedAxes>;
  static double sum_terms(const std::vector<Term>& terms, const std::array<double, kAeroVariableCount>& v,
                          const Brackets& shared);

  AeroForceAxes force_axes_;
  std::vector<Axis> axes_shared_;
  std::array<std::vector<Term>, 6> terms_;  // C_D, C_Y, C_L, C_ell, C_m, C_n
  double C_D_q_, C_Y_p_, C_Y_r_, C_L_q_, C_ell_p_, C_ell_r_, C_m_q_, C_n_p_, C_n_r_;
  double damping_min_airspeed_;
  Vec3 p_BoP_B_;
  ReferenceGeometry geo_;
};

}  // namespace uavdyn
