#pragma once
/// @file
/// A force component whose forces and moments come from a DAVE-ML (ANSI/AIAA S-119) model: an
/// aerodynamic model that outputs body-axis coefficients (the NESC F-16's F16_aero.dml: CX, CY,
/// CZ, Cl, Cm, Cn) or dimensional body-axis forces and moments, or a propulsion model that outputs
/// body-axis thrust (F16_prop.dml: FEX ... TEN).
///
/// The model's inputs and outputs are matched to uavdyn's quantities by their S-119 standard
/// names (the variableDef `name`, compared without regard to case: F16_prop.dml writes
/// `altitudeMSL`), with overrides from the vehicle file; units are converted at that boundary with
/// daveml/units.hpp (the model is evaluated in its own units). The matching is compiled once into
/// slot indices and unit factors: calc_wrench looks nothing up by name and allocates nothing.
/// Equations and the table of standard names: docs/models.md, "DAVE-ML force components".

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "uavdyn/forces/force_component.hpp"
#include "uavdyn/daveml/model.hpp"
#include "uavdyn/vocabulary/reference_geometry.hpp"

namespace uavdyn {

/// A uavdyn quantity that a DAVE-ML model input can read (SI; the model gets it in its own unit).
enum class DavemlInput : std::uint8_t {
  none,      ///< not fed: the input keeps its default (initialValue)
  airspeed,  ///< fc.air.airspeed, true airspeed relative to the air (m/s); S-119 trueAirspeed
  alpha,     ///< fc.air.alpha (rad); angleOfAttack
  beta,      ///< fc.air.beta (rad); angleOfSideslip
  p,
  q,
  r,               ///< fc.w_AB_B, body rates relative to the air mass (rad/s); bodyAngularRate_Roll/Pitch/Yaw
  mach,            ///< fc.mach (-); mach
  qbar,            ///< fc.qbar (Pa); dynamicPressure
  h,               ///< fc.geo.h, height above the ellipsoid (m); altitudeMsl
  density,         ///< fc.atmosphere.density (kg/m^3); airDensity
  speed_of_sound,  ///< fc.atmosphere.speed_of_sound (m/s); speedOfSound
  elevator,        ///< fc.deflections.elevator (rad); elevatorDeflection
  aileron,         ///< fc.deflections.aileron (rad); aileronDeflection
  rudder,          ///< fc.deflections.rudder (rad); rudderDeflection
  flaps,           ///< fc.deflections.flaps (rad); flapDeflection
  throttle,        ///< fc.deflections.throttle (0..1, a fraction: 100 pct); powerLeverAngle
};
/// Number of DavemlInput enumerators.
inline constexpr int kDavemlInputCount = 17;

/// What a DAVE-ML model output gives: body-axis coefficients or dimensional body-axis loads.
enum class DavemlOutput : std::uint8_t {
  none,  ///< not used
  C_X,
  C_Y,
  C_Z,  ///< body-axis force coefficients (-): F_B = qbar S (C_X, C_Y, C_Z); aeroBodyForceCoefficient_X/Y/Z
  C_ell,
  C_m,
  C_n,  ///< body-axis moment coefficients (-): M_P = qbar S (b C_ell, c C_m, b C_n);
        ///< aeroBodyMomentCoefficient_Roll/Pitch/Yaw
  C_D,
  C_L,  ///< drag and lift coefficients (-), in the wind axes: F_B += qbar S R_BW (-C_D, 0, -C_L);
        ///< totalCoefficientOfDrag, totalCoefficientOfLift (NASA's check-case files)
  F_X,
  F_Y,
  F_Z,  ///< body-axis force (N); aeroBodyForce_X/Y/Z, thrustBodyForce_X/Y/Z
  M_X,
  M_Y,
  M_Z,  ///< body-axis moment about P (N m); aeroBodyMoment_Roll/Pitch/Yaw, thrustBodyMoment_Roll/Pitch/Yaw
};
/// Number of DavemlOutput enumerators.
inline constexpr int kDavemlOutputCount = 15;

/// Key of a quantity in a vehicle file: "airspeed", "alpha", ..., "throttle", "none".
std::string_view to_string(DavemlInput v);
/// Key of an output: "C_X", ..., "M_Z", "none".
std::string_view to_string(DavemlOutput v);
/// The quantity whose key is `key`, or nothing.
std::optional<DavemlInput> daveml_input_from_string(std::string_view key);
/// The output whose key is `key`, or nothing.
std::optional<DavemlOutput> daveml_output_from_string(std::string_view key);
/// The S-119 standard name matched to `v` by default ("trueAirspeed", ...; "" for none).
std::string_view standard_name(DavemlInput v);
/// The S-119 standard names matched to `v` by default (aero and thrust spellings; none for none).
std::vector<std::string_view> standard_names(DavemlOutput v);

/// Parameters of a DAVE-ML force component.
struct DavemlForcesParams {
  /// The loaded model (io/daveml_file.hpp); shared between copies of the parameters. Required.
  std::shared_ptr<const DavemlModel> model;
  /// The component's name in logs: "aero" for the aerodynamics, the unit's name for propulsion.
  std::string name = "aero";
  /// Overrides of the matching by standard names: (model variable varID or name, quantity). A
  /// quantity `none` leaves that input at its default.
  std::vector<std::pair<std::string, DavemlInput>> inputs;
  /// Overrides: (model variable varID or name, output). `none` drops a matched output.
  std::vector<std::pair<std::string, DavemlOutput>> outputs;
  /// The model's moment reference point P from the CG, in B (m).
  Vec3 p_BoP_B = Vec3::Zero();

  /// Throws ConfigError naming `prefix`: a model is required; the name is not empty; the
  /// reference point is finite; each override names a model variable (did-you-mean) once.
  void validate(const std::string& prefix = "vehicle.aerodynamics") const;
};

/// The DAVE-ML force component:
///
///   inputs:  x_file = (x_SI - offset) / scale for each matched input (daveml/units.hpp),
///   outputs: y_SI = scale y_file + offset;
///   F_B = qbar S (C_X, C_Y, C_Z) + (F_X, F_Y, F_Z),
///   M_P = qbar S (b C_ell, c C_m, b C_n) + (M_X, M_Y, M_Z),   M_Bo = M_P + p_BoP_B x F_B,
///
/// with S, b, c the vehicle's reference geometry (which must equal the model's own
/// referenceWingArea / Span / Chord where the model states them). At construction every model
/// input is matched to a quantity (by standard name, then the overrides) or keeps its default; an
/// input with neither, a matched variable that the model computes, a matched variable with a unit
/// that daveml/units.hpp does not know, a coefficient output whose unit is not "nd", and a model
/// with no matched output are ConfigErrors. (The unit's dimension is not checked against the
/// quantity's: units.hpp knows factors, not dimensions.)
///
/// Thread safety: the model is shared and const; each thread evaluates it in a scratch of its own
/// (thread_local, made on a thread's first call, reused afterwards: no allocation after it).
class DavemlForces final : public ForceComponent {
 public:
  /// Validates the parameters and the reference geometry and compiles the matching.
  DavemlForces(const DavemlForcesParams& params, const ReferenceGeometry& geometry);

  std::string_view name() const override { return name_; }

  /// Wrench about Bo, in B. Reads fc only (u and x unused). Does not allocate after a thread's
  /// first call.
  Wrench calc_wrench(const FlightCondition& fc, const Controls& u, const StateVector& x) const override;

  /// The model outputs matched to each DavemlOutput (varIDs; "" where none), for reports.
  std::array<std::string, kDavemlOutputCount> output_variables() const;
  /// The model inputs matched to each model input slot: (varID, quantity), for reports.
  std::vector<std::pair<std::string, DavemlInput>> input_variables() const;

 private:
  struct In {
    int slot;
    DavemlInput q;
    double inv_scale, offset;  // x_file = (x_SI - offset) * inv_scale
  };
  struct Out {
    int slot;
    DavemlOutput o;
    double scale, offset;  // y_SI = scale y_file + offset
  };
  daveml::ProgramData& scratch() const;

  std::shared_ptr<const DavemlModel> model_;
  std::string name_;
  std::vector<In> in_;
  std::vector<Out> out_;
  Vec3 p_BoP_B_;
  ReferenceGeometry geo_;
  std::uint64_t id_;  // unique per component: the key of its thread-local scratch
  bool wind_axes_ = false;  // C_D or C_L is mapped
};

}  // namespace uavdyn
