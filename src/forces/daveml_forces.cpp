#include "uavdyn/forces/daveml_forces.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "uavdyn/core/error.hpp"
#include "uavdyn/daveml/units.hpp"
#include "uavdyn/daveml/variable_lookup.hpp"
#include "uavdyn/frames/aero_frames.hpp"

namespace uavdyn {

namespace {

struct InputName {
  DavemlInput q;
  std::string_view key, standard;
};
constexpr InputName kInputs[] = {
    {DavemlInput::none, "none", ""},
    {DavemlInput::airspeed, "airspeed", "trueAirspeed"},
    {DavemlInput::alpha, "alpha", "angleOfAttack"},
    {DavemlInput::beta, "beta", "angleOfSideslip"},
    {DavemlInput::p, "p", "bodyAngularRate_Roll"},
    {DavemlInput::q, "q", "bodyAngularRate_Pitch"},
    {DavemlInput::r, "r", "bodyAngularRate_Yaw"},
    {DavemlInput::mach, "mach", "mach"},
    {DavemlInput::qbar, "qbar", "dynamicPressure"},
    {DavemlInput::h, "h", "altitudeMsl"},
    {DavemlInput::density, "density", "airDensity"},
    {DavemlInput::speed_of_sound, "speed_of_sound", "speedOfSound"},
    {DavemlInput::elevator, "elevator", "elevatorDeflection"},
    {DavemlInput::aileron, "aileron", "aileronDeflection"},
    {DavemlInput::rudder, "rudder", "rudderDeflection"},
    {DavemlInput::flaps, "flaps", "flapDeflection"},
    {DavemlInput::throttle, "throttle", "powerLeverAngle"},
};
static_assert(std::size(kInputs) == kDavemlInputCount);

struct OutputName {
  DavemlOutput o;
  std::string_view key, aero, thrust;
};
constexpr OutputName kOutputs[] = {
    {DavemlOutput::none, "none", "", ""},
    {DavemlOutput::C_X, "C_X", "aeroBodyForceCoefficient_X", ""},
    {DavemlOutput::C_Y, "C_Y", "aeroBodyForceCoefficient_Y", ""},
    {DavemlOutput::C_Z, "C_Z", "aeroBodyForceCoefficient_Z", ""},
    {DavemlOutput::C_ell, "C_ell", "aeroBodyMomentCoefficient_Roll", ""},
    {DavemlOutput::C_m, "C_m", "aeroBodyMomentCoefficient_Pitch", ""},
    {DavemlOutput::C_n, "C_n", "aeroBodyMomentCoefficient_Yaw", ""},
    {DavemlOutput::C_D, "C_D", "totalCoefficientOfDrag", ""},
    {DavemlOutput::C_L, "C_L", "totalCoefficientOfLift", ""},
    {DavemlOutput::F_X, "F_X", "aeroBodyForce_X", "thrustBodyForce_X"},
    {DavemlOutput::F_Y, "F_Y", "aeroBodyForce_Y", "thrustBodyForce_Y"},
    {DavemlOutput::F_Z, "F_Z", "aeroBodyForce_Z", "thrustBodyForce_Z"},
    {DavemlOutput::M_X, "M_X", "aeroBodyMoment_Roll", "thrustBodyMoment_Roll"},
    {DavemlOutput::M_Y, "M_Y", "aeroBodyMoment_Pitch", "thrustBodyMoment_Pitch"},
    {DavemlOutput::M_Z, "M_Z", "aeroBodyMoment_Yaw", "thrustBodyMoment_Yaw"},
};
static_assert(std::size(kOutputs) == kDavemlOutputCount);

bool is_coefficient(DavemlOutput o) { return o >= DavemlOutput::C_X && o <= DavemlOutput::C_L; }

std::atomic<std::uint64_t> next_id{1};

}  // namespace

std::string_view to_string(DavemlInput v) { return kInputs[static_cast<int>(v)].key; }
std::string_view to_string(DavemlOutput v) { return kOutputs[static_cast<int>(v)].key; }
std::string_view standard_name(DavemlInput v) { return kInputs[static_cast<int>(v)].standard; }
std::vector<std::string_view> standard_names(DavemlOutput v) {
  std::vector<std::string_view> out;
  for (std::string_view n : {kOutputs[static_cast<int>(v)].aero, kOutputs[static_cast<int>(v)].thrust}) {
    if (!n.empty()) {
      out.push_back(n);
    }
  }
  return out;
}

std::optional<DavemlInput> daveml_input_from_string(std::string_view key) {
  for (const InputName& n : kInputs) {
    if (n.key == key) {
      return n.q;
    }
  }
  return std::nullopt;
}

std::optional<DavemlOutput> daveml_output_from_string(std::string_view key) {
  for (const OutputName& n : kOutputs) {
    if (n.key == key) {
      return n.o;
    }
  }
  return std::nullopt;
}

void DavemlForcesParams::validate(const std::string& prefix) const {
  if (!model) {
    throw ConfigError(fmt::format("{}.file: a DAVE-ML model is required", prefix));
  }
  if (name.empty()) {
    throw ConfigError(fmt::format("{}.name: must not be empty", prefix));
  }
  if (!p_BoP_B.allFinite()) {
    throw ConfigError(fmt::format("{}.reference_point_m = [{}, {}, {}]: must be finite", prefix, p_BoP_B.x(),
                                  p_BoP_B.y(), p_BoP_B.z()));
  }
  const auto check = [&](const auto& list, const char* key) {
    std::vector<int> seen;
    for (const auto& [var, q] : list) {
      const int slot = daveml::find_variable(model->program, var, fmt::format("{}.{}", prefix, key));
      if (std::find(seen.begin(), seen.end(), slot) != seen.end()) {
        throw ConfigError(fmt::format("{}.{} '{}': the variable is mapped twice", prefix, key, var));
      }
      seen.push_back(slot);
      (void)q;
    }
  };
  check(inputs, "inputs");
  check(outputs, "outputs");
}

DavemlForces::DavemlForces(const DavemlForcesParams& params, const ReferenceGeometry& geometry)
    : model_(params.model), name_(params.name), p_BoP_B_(params.p_BoP_B), geo_(geometry), id_(next_id++) {
  const std::string prefix = params.name == "aero" ? "vehicle.aerodynamics" : "vehicle.propulsion." + params.name;
  params.validate(prefix);
  geometry.validate();
  const daveml::Program& program = model_->program;
  const int n = program.variable_count();

  // Inputs: by standard name, then the overrides.
  std::vector<DavemlInput> in_of(static_cast<std::size_t>(n), DavemlInput::none);
  for (int slot : program.inputs()) {
    for (const InputName& q : kInputs) {
      if (q.q != DavemlInput::none && daveml::same_standard_name(program.variable(slot).name, q.standard)) {
        in_of[static_cast<std::size_t>(slot)] = q.q;
      }
    }
  }
  const auto is_input = [&](int slot) {
    return std::find(program.inputs().begin(), program.inputs().end(), slot) != program.inputs().end();
  };
  for (const auto& [var, q] : params.inputs) {
    const int slot = daveml::find_variable(program, var, prefix + ".inputs");
    if (!is_input(slot)) {
      throw ConfigError(
          fmt::format("{}.inputs '{}': the model computes this variable; only its inputs can be fed", prefix, var));
    }
    in_of[static_cast<std::size_t>(slot)] = q;
  }
  for (int slot : program.inputs()) {
    const daveml::VariableInfo& v = program.variable(slot);
    const DavemlInput q = in_of[static_cast<std::size_t>(slot)];
    if (q == DavemlInput::none) {
      if (!v.has_default) {
        throw ConfigError(fmt::format(
            "{}: the model {} input '{}' ({}, line {}) has no default and matches no uavdyn quantity by its "
            "standard name: map it under {}.inputs",
            prefix, program.file(), v.id, v.name, v.line, prefix));
      }
      continue;
    }
    const daveml::SiConversion c = daveml::si_conversion_of(v, prefix + ".inputs");
    in_.push_back({slot, q, 1.0 / c.scale, c.offset});
  }

  // Outputs: by standard name among the isOutput variables, then the overrides.
  std::vector<DavemlOutput> out_of(static_cast<std::size_t>(n), DavemlOutput::none);
  for (int slot : program.outputs()) {
    for (const OutputName& o : kOutputs) {
      if (o.o == DavemlOutput::none) {
        continue;
      }
      const std::string& name = program.variable(slot).name;
      if (daveml::same_standard_name(name, o.aero) ||
          (!o.thrust.empty() && daveml::same_standard_name(name, o.thrust))) {
        out_of[static_cast<std::size_t>(slot)] = o.o;
      }
    }
  }
  for (const auto& [var, o] : params.outputs) {
    out_of[static_cast<std::size_t>(daveml::find_variable(program, var, prefix + ".outputs"))] = o;
  }
  for (int slot = 0; slot < n; ++slot) {
    const DavemlOutput o = out_of[static_cast<std::size_t>(slot)];
    if (o == DavemlOutput::none) {
      continue;
    }
    const daveml::VariableInfo& v = program.variable(slot);
    for (const Out& other : out_) {
      if (other.o == o) {
        throw ConfigError(fmt::format("{}.outputs: both '{}' and '{}' give {}", prefix, program.variable(other.slot).id,
                                      v.id, to_string(o)));
      }
    }
    if (is_coefficient(o) && v.units != "nd") {
      throw ConfigError(
          fmt::format("{}.outputs '{}': the coefficient {} must be non-dimensional (units \"nd\"), "
                      "the model writes '{}'",
                      prefix, v.id, to_string(o), v.units));
    }
    const daveml::SiConversion c = daveml::si_conversion_of(v, prefix + ".outputs");
    out_.push_back({slot, o, c.scale, c.offset});
    wind_axes_ = wind_axes_ || o == DavemlOutput::C_D || o == DavemlOutput::C_L;
  }
  if (out_.empty()) {
    throw ConfigError(fmt::format(
        "{}: the model {} has no output that gives a force, a moment or a coefficient (by the S-119 standard "
        "names aeroBodyForceCoefficient_X ..., totalCoefficientOfDrag, totalCoefficientOfLift, aeroBodyForce_X ..., "
        "thrustBodyForce_X ...): map them under "
        "{}.outputs",
        prefix, program.file(), prefix));
  }

  // The model's own reference geometry, where it states it, must be the vehicle's.
  daveml::ProgramData data = program.make_data();
  program.evaluate(data);
  const std::pair<std::string_view, double> refs[] = {
      {"referenceWingArea", geo_.area}, {"referenceWingSpan", geo_.span}, {"referenceWingChord", geo_.chord}};
  for (const auto& [ref, ours] : refs) {
    for (int slot = 0; slot < n; ++slot) {
      const daveml::VariableInfo& v = program.variable(slot);
      if (!daveml::same_standard_name(v.name, ref)) {
        continue;
      }
      const double theirs = daveml::to_si(data.values[static_cast<std::size_t>(slot)], v.units);
      if (!(std::abs(theirs - ours) <= 1e-9 * std::abs(theirs))) {
        throw ConfigError(fmt::format("vehicle.reference: {} of the model {} is {} SI ({} {}), the vehicle's is {}",
                                      ref, program.file(), theirs, data.values[static_cast<std::size_t>(slot)], v.units,
                                      ours));
      }
    }
  }
}

daveml::ProgramData& DavemlForces::scratch() const {
  struct Slot {
    std::uint64_t id = 0;
    daveml::ProgramData data;
  };
  constexpr unsigned kSlots = 8;
  thread_local std::array<Slot, kSlots> slots;
  thread_local unsigned next = 0;
  for (Slot& s : slots) {
    if (s.id == id_) {
      return s.data;
    }
  }
  Slot& s = slots[next++ % kSlots];
  s.id = id_;
  s.data = model_->program.make_data();
  return s.data;
}

Wrench DavemlForces::calc_wrench(const FlightCondition& fc, const Controls& u, const StateVector& x) const {
  (void)u;
  (void)x;
  daveml::ProgramData& data = scratch();
  for (const In& in : in_) {
    double v = 0.0;
    switch (in.q) {
      case DavemlInput::none:
        continue;
      case DavemlInput::airspeed:
        v = fc.air.airspeed;
        break;
      case DavemlInput::alpha:
        v = fc.air.alpha;
        break;
      case DavemlInput::beta:
        v = fc.air.beta;
        break;
      case DavemlInput::p:
        v = fc.w_AB_B.x();
        break;
      case DavemlInput::q:
        v = fc.w_AB_B.y();
        break;
      case DavemlInput::r:
        v = fc.w_AB_B.z();
        break;
      case DavemlInput::mach:
        v = fc.mach;
        break;
      case DavemlInput::qbar:
        v = fc.qbar;
        break;
      case DavemlInput::h:
        v = fc.geo.h;
        break;
      case DavemlInput::density:
        v = fc.atmosphere.density;
        break;
      case DavemlInput::speed_of_sound:
        v = fc.atmosphere.speed_of_sound;
        break;
      case DavemlInput::elevator:
        v = fc.deflections.elevator;
        break;
      case DavemlInput::aileron:
        v = fc.deflections.aileron;
        break;
      case DavemlInput::rudder:
        v = fc.deflections.rudder;
        break;
      case DavemlInput::flaps:
        v = fc.deflections.flaps;
        break;
      case DavemlInput::throttle:
        v = fc.deflections.throttle;
        break;
    }
    data.values[static_cast<std::size_t>(in.slot)] = (v - in.offset) * in.inv_scale;
  }
  model_->program.evaluate(data);
  std::array<double, kDavemlOutputCount> y{};
  for (const Out& out : out_) {
    y[static_cast<std::size_t>(out.o)] = out.scale * data.values[static_cast<std::size_t>(out.slot)] + out.offset;
  }
  const auto at = [&](DavemlOutput o) { return y[static_cast<std::size_t>(o)]; };
  const double qS = fc.qbar * geo_.area;
  Wrench w;
  w.F_B = Vec3(at(DavemlOutput::F_X), at(DavemlOutput::F_Y), at(DavemlOutput::F_Z)) +
          qS * Vec3(at(DavemlOutput::C_X), at(DavemlOutput::C_Y), at(DavemlOutput::C_Z));
  if (wind_axes_) {
    // Drag along -x_W (against the relative wind), lift along -z_W (in the plane of symmetry).
    const AirData& a = fc.air;
    w.F_B += calc_R_WB(a.cos_alpha, a.sin_alpha, a.cos_beta, a.sin_beta).transpose() *
             Vec3(-qS * at(DavemlOutput::C_D), 0.0, -qS * at(DavemlOutput::C_L));
  }
  w.M_B = Vec3(at(DavemlOutput::M_X), at(DavemlOutput::M_Y), at(DavemlOutput::M_Z)) +
          qS * Vec3(geo_.span * at(DavemlOutput::C_ell), geo_.chord * at(DavemlOutput::C_m),
                    geo_.span * at(DavemlOutput::C_n));
  shift_to_cg(w, p_BoP_B_);
  return w;
}

std::array<std::string, kDavemlOutputCount> DavemlForces::output_variables() const {
  std::array<std::string, kDavemlOutputCount> out;
  for (const Out& o : out_) {
    out[static_cast<std::size_t>(o.o)] = model_->program.variable(o.slot).id;
  }
  return out;
}

std::vector<std::pair<std::string, DavemlInput>> DavemlForces::input_variables() const {
  std::vector<std::pair<std::string, DavemlInput>> out;
  for (const In& in : in_) {
    out.emplace_back(model_->program.variable(in.slot).id, in.q);
  }
  return out;
}

}  // namespace uavdyn
