#pragma once
/// @file
/// The stability-derivative aerodynamics of Beard & McLain, "Small Unmanned Aircraft: Theory and
/// Practice" (Princeton University Press, 2012), ch. 4 (lift and stall blend eqs. 4.9-4.10, drag
/// polar eq. 4.11, the longitudinal and lateral expansions around them), as implemented
/// in the book's simulator mavsim (randybeard/mavsim_public, 2020 and later), whose published
/// chap4 checks it reproduces. Equations and evidence: docs/models.md, "Beard & McLain aerodynamics".

#include <string>
#include <string_view>

#include "uavdyn/forces/aero_coefficients.hpp"
#include "uavdyn/vocabulary/reference_geometry.hpp"
#include "uavdyn/forces/force_component.hpp"

namespace uavdyn {

/// The drag coefficient's dependence on alpha (the q and elevator terms are added to either).
enum class BeardMcLainDragModel {
  /// C_D(alpha) = C_D_p + (C_L_0 + C_L_alpha alpha)^2 / (pi e AR), AR = b^2 / S: parasitic drag
  /// plus induced drag of the linear lift (book eq. 4.11; mavsim 2020). C_D_0, C_D_alpha unused.
  quadratic_polar,
  /// C_D(alpha) = C_D_0 + C_D_alpha alpha (the linear derivative of Table E.2).
  /// C_D_p and e unused.
  linear,
};

/// Name of a drag model as written in a vehicle file ("quadratic_polar", "linear").
std::string_view to_string(BeardMcLainDragModel m);

/// Coefficients of the Beard & McLain model (per rad; in a vehicle file each key is the field name,
/// `aerodynamics: {model: beard_mclain, C_L_0: 0.23, ...}`). Every coefficient defaults to 0; the
/// stall-blend and polar shape parameters default to the Aerosonde values (M 50, alpha0 0.47 rad,
/// e 0.9). aerosonde_mavsim2020() and aerosonde_book2012() return the published sets.
/// The book's Table E.2 also lists "epsilon" (0.1592; mavsim 0.16): no equation of the model
/// uses it, and it is not the Oswald factor (that is e), so it has no field here.
struct BeardMcLainAeroParams {
  // Lift (C_L(alpha) of eqs. 4.9-4.10 plus the rate and elevator terms).
  double C_L_0 = 0.0;        ///< lift at alpha = 0 (-)
  double C_L_alpha = 0.0;    ///< lift-curve slope (1/rad)
  double C_L_q = 0.0;        ///< lift per q c / (2 Va) (1/rad)
  double C_L_delta_e = 0.0;  ///< lift per elevator (1/rad)
  // Drag (C_D(alpha) of eq. 4.11 or the linear form, plus the rate and elevator terms).
  double C_D_0 = 0.0;        ///< drag at alpha = 0, linear model (-)
  double C_D_alpha = 0.0;    ///< drag per alpha, linear model (1/rad)
  double C_D_p = 0.0;        ///< parasitic drag, quadratic polar (-)
  double C_D_q = 0.0;        ///< drag per q c / (2 Va) (1/rad)
  double C_D_delta_e = 0.0;  ///< drag per elevator (1/rad); linear in delta_e, sign included
  // Pitching moment: alpha, q c/(2Va), elevator.
  double C_m_0 = 0.0, C_m_alpha = 0.0, C_m_q = 0.0, C_m_delta_e = 0.0;  ///< (-, 1/rad)
  // Side force, rolling and yawing moment: beta, p b/(2Va), r b/(2Va), aileron, rudder.
  double C_Y_0 = 0.0, C_Y_beta = 0.0, C_Y_p = 0.0, C_Y_r = 0.0, C_Y_delta_a = 0.0, C_Y_delta_r = 0.0;
  double C_ell_0 = 0.0, C_ell_beta = 0.0, C_ell_p = 0.0, C_ell_r = 0.0, C_ell_delta_a = 0.0, C_ell_delta_r = 0.0;
  double C_n_0 = 0.0, C_n_beta = 0.0, C_n_p = 0.0, C_n_r = 0.0, C_n_delta_a = 0.0, C_n_delta_r = 0.0;
  // Shape of the stall blend and of the polar.
  double M = 50.0;       ///< transition rate of the sigmoid (1/rad), finite and > 0
  double alpha0 = 0.47;  ///< stall angle of the sigmoid (rad), finite and in (0, pi/2)
  double e = 0.9;        ///< Oswald efficiency factor of the polar (-), finite and > 0
  BeardMcLainDragModel drag_model = BeardMcLainDragModel::quadratic_polar;  ///< key drag_model
  /// Floor of the airspeed in the non-dimensional rates p b / (2 V) etc. (m/s), as in ConstantAero;
  /// key damping_min_airspeed_mps. Only matters below it, where qbar ~ Va^2 makes the rate terms
  /// vanish anyway: at Va = 0 the wrench is exactly 0.
  double damping_min_airspeed = 0.1524;
  Vec3 p_BoP_B = Vec3::Zero();  ///< moment reference point P from the CG, in B (m); key reference_point_m

  /// Throws ConfigError naming `prefix`.<key>, the value and the rule: every coefficient finite;
  /// M finite and > 0; alpha0 finite and in (0, pi/2); e finite and > 0; drag_model one of the
  /// enumerators; damping_min_airspeed_mps finite and > 0; reference_point_m finite.
  void validate(const std::string& prefix = "vehicle.aerodynamics") const;
};

/// Aerosonde coefficients of mavsim (randybeard/mavsim_public, parameters/aerosonde_parameters.py;
/// refdata params_mavsim2020.json), quadratic polar with C_D_p = 0.
BeardMcLainAeroParams aerosonde_mavsim2020();
/// Aerosonde coefficients of the 2012 book, Appendix E, Tables E.1-E.2 (refdata
/// params_book2012.json), quadratic polar with C_D_p = 0.0437 (switch drag_model to linear for
/// C_D_0 + C_D_alpha alpha).
BeardMcLainAeroParams aerosonde_book2012();
/// Aerosonde reference geometry (both sources): S 0.55 m^2, b 2.8956 m, c 0.18994 m.
ReferenceGeometry aerosonde_geometry();

/// The model, with Va the airspeed, (alpha, beta) from fc.air, (p, q, r) = fc.w_AB_B (rates
/// relative to the air mass), p' = p b / (2 V'), q' = q c / (2 V'), r' = r b / (2 V'),
/// V' = max(Va, damping_min_airspeed), and the effective deflections fc.deflections
/// (delta_e, delta_a, delta_r; flaps and throttle are not used):
///
///   sigma(a) = (1 + e^-M(a-a0) + e^M(a+a0)) / ((1 + e^-M(a-a0)) (1 + e^M(a+a0)))
///   C_L(a)   = (1 - sigma) (C_L_0 + C_L_alpha a) + sigma 2 sign(a) sin^2(a) cos(a)
///   C_D(a)   = C_D_p + (C_L_0 + C_L_alpha a)^2 / (pi e AR)     or   C_D_0 + C_D_alpha a
///   C_L = C_L(a) + C_L_q q' + C_L_delta_e de,   C_D = C_D(a) + C_D_q q' + C_D_delta_e de
///   C_Y = C_Y_0 + C_Y_beta beta + C_Y_p p' + C_Y_r r' + C_Y_delta_a da + C_Y_delta_r dr
///   C_ell, C_n likewise with C_ell_*, C_n_*;   C_m = C_m_0 + C_m_alpha a + C_m_q q' + C_m_delta_e de
///
/// Forces in stability axes turned to B (calc_stability_axes_wrench): fx = -D cos a + L sin a,
/// fy = qbar S C_Y, fz = -D sin a - L cos a with D = qbar S C_D, L = qbar S C_L; moments about P
/// (qbar S b C_ell, qbar S c C_m, qbar S b C_n); the wrench is then moved to Bo (shift_to_cg).
/// Valid for the small-aircraft regime of the book (incompressible, |beta| small); the sigmoid
/// blends to the flat-plate lift past |alpha| = alpha0.
class BeardMcLainAero final : public ForceComponent {
 public:
  /// Validates both parameter sets (throws ConfigError).
  BeardMcLainAero(const BeardMcLainAeroParams& params, const ReferenceGeometry& geometry);

  std::string_view name() const override { return "aero"; }

  /// The six coefficients at fc (C_D, C_Y, C_L in stability axes; moments about body axes at P).
  AeroCoefficients calc_coefficients(const FlightCondition& fc) const;
  /// Wrench about Bo, in B. Reads fc only (u and x unused). Does not allocate.
  Wrench calc_wrench(const FlightCondition& fc, const Controls& u, const StateVector& x) const override;

  /// Blending function sigma(alpha) of eq. 4.10 (0 attached flow, 1 fully stalled), alpha in rad.
  /// Evaluated as 1 - s(M (a0 - a)) s(M (a0 + a)) with the logistic s(x) = 1 / (1 + e^-x), which is
  /// the same function; sigma is even in alpha, and with g = e^(-M |alpha|) and E0 = e^(-M a0) the
  /// product is g / ((1 + E0 g)(g + E0)): one exponential of a non-positive argument, so no
  /// overflow to inf / inf for any M and alpha.
  double calc_sigma(double alpha) const;
  /// Static lift C_L(alpha) of eq. 4.9 (no rate or elevator term), alpha in rad.
  double calc_CL_alpha(double alpha) const;
  /// Static drag C_D(alpha) of the chosen drag model (no rate or elevator term), alpha in rad.
  double calc_CD_alpha(double alpha) const;

  const BeardMcLainAeroParams& params() const { return p_; }
  const ReferenceGeometry& geometry() const { return geo_; }

 private:
  double lift_static(double alpha, double sin_alpha, double cos_alpha) const;

  BeardMcLainAeroParams p_;
  ReferenceGeometry geo_;
  double k_induced_ = 0.0;  // 1 / (pi e AR), AR = b^2 / S
  double exp_minus_M_alpha0_ = 0.0;  // E0 = e^(-M alpha0) of calc_sigma
};

}  // namespace uavdyn
