#include "uavdyn/loop/daveml_controller.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "uavdyn/core/error.hpp"
#include "uavdyn/daveml/units.hpp"
#include "uavdyn/daveml/variable_lookup.hpp"
#include "uavdyn/math/euler.hpp"
#include "uavdyn/vocabulary/state_vector.hpp"

namespace uavdyn {

namespace {

constexpr std::string_view kFeedNames[] = {"altitudeMsl",          "trueAirspeed",
                                           "equivalentAirspeed",   "angleOfAttack",
                                           "angleOfSideslip",      "eulerAngle_Roll",
                                           "eulerAngle_Pitch",     "eulerAngle_Yaw",
                                           "bodyAngularRate_Roll", "bodyAngularRate_Pitch",
                                           "bodyAngularRate_Yaw",  "geLatitude",
                                           "geLongitude",          "mach"};
// One name per feedback after none, cross_track excepted (it is fed to the input the params name).
static_assert(std::size(kFeedNames) == kDavemlFeedbackCount - 2);

constexpr std::string_view kOutNames[] = {"elevatorDeflection", "aileronDeflection", "rudderDeflection",
                                          "powerLeverAngle"};

/// Sea-level density of the standard atmosphere (kg/m^3), for the equivalent airspeed.
constexpr double kRho0 = 1.225;

bool is_input(const daveml::Program& program, int slot) {
  return std::find(program.inputs().begin(), program.inputs().end(), slot) != program.inputs().end();
}

DavemlFeedback feedback_of(const daveml::VariableInfo& v) {
  for (int i = 1; i < kDavemlFeedbackCount - 1; ++i) {
    if (daveml::same_standard_name(v.name, kFeedNames[i - 1])) {
      return static_cast<DavemlFeedback>(i);
    }
  }
  return DavemlFeedback::none;
}

}  // namespace

std::string_view standard_name(DavemlFeedback f) {
  return f == DavemlFeedback::none || f == DavemlFeedback::cross_track ? std::string_view()
                                                                       : kFeedNames[static_cast<int>(f) - 1];
}

void check_settable_input(const daveml::Program& program, const std::string& var, double value,
                          const std::string& where) {
  const int slot = daveml::find_variable(program, var, where);
  if (!is_input(program, slot)) {
    throw ConfigError(fmt::format("{} '{}': the model computes this variable; only an input can be set", where, var));
  }
  if (feedback_of(program.variable(slot)) != DavemlFeedback::none) {
    throw ConfigError(fmt::format("{} '{}': fed back from the flight condition ({}), not settable", where, var,
                                  program.variable(slot).name));
  }
  if (!std::isfinite(value)) {
    throw ConfigError(fmt::format("{} '{}' = {}: must be finite", where, var, value));
  }
}

void DavemlControllerParams::validate(const std::string& prefix) const {
  if (!model) {
    throw ConfigError(fmt::format("{}.file: a DAVE-ML model is required", prefix));
  }
  if (!(std::isfinite(period_s) && period_s >= 0)) {
    throw ConfigError(fmt::format("{}.period_s = {}: must be finite and >= 0", prefix, period_s));
  }
  if (!std::isfinite(track_course)) {
    throw ConfigError(fmt::format("{}.track_course_deg = {}: must be finite", prefix, track_course));
  }
  for (const auto& [t_s, y] : track_offsets) {
    if (!(std::isfinite(t_s) && t_s >= 0 && std::isfinite(y))) {
      throw ConfigError(fmt::format("{}.track_offsets: ({}, {}): the time must be finite and >= 0, the offset finite",
                                    prefix, t_s, y));
    }
  }
  const daveml::Program& program = model->program;
  for (const auto& [var, value] : set) {
    check_settable_input(program, var, value, prefix + ".set");
  }
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const DavemlCommandStep& c = commands[i];
    const std::string where = fmt::format("{}.commands[{}]", prefix, i);
    check_settable_input(program, c.variable, c.value, where);
    if (!(std::isfinite(c.t_s) && c.t_s >= 0)) {
      throw ConfigError(fmt::format("{}.t_s = {}: must be finite and >= 0", where, c.t_s));
    }
  }
}

DavemlController::DavemlController(const DavemlControllerParams& params)
    : model_(params.model), initial_(params.initial_controls) {
  params.validate();
  const daveml::Program& program = model_->program;
  data_ = program.make_data();
  period_ = params.period_s;
  std::vector<char> given(static_cast<std::size_t>(program.variable_count()), 0);
  for (const auto& [var, value] : params.set) {
    const int slot = program.index(var);
    data_.values[static_cast<std::size_t>(slot)] = value;
    given[static_cast<std::size_t>(slot)] = 1;
  }
  int track_slot = -1;
  if (!params.track_input.empty()) {
    track_slot = find_input(params.track_input);
    given[static_cast<std::size_t>(track_slot)] = 1;
    track_sin_ = std::sin(params.track_course);
    track_cos_ = std::cos(params.track_course);
    track_offsets_ = params.track_offsets;
    std::stable_sort(track_offsets_.begin(), track_offsets_.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
  }
  for (const DavemlCommandStep& c : params.commands) {
    const int slot = program.index(c.variable);
    const double at_start = data_.values[static_cast<std::size_t>(slot)];  // set, or its default
    if (c.change && !std::isfinite(at_start)) {
      throw ConfigError(fmt::format("controller.commands: a change of '{}' needs its value at t = 0: the input has "
                                    "no default; give it under controller.set",
                                    c.variable));
    }
    steps_.push_back({c.t_s, slot, c.change ? at_start + c.value : c.value});
    given[static_cast<std::size_t>(slot)] = 1;
  }
  std::stable_sort(steps_.begin(), steps_.end(), [](const Step& a, const Step& b) { return a.t < b.t; });
  for (int slot : program.inputs()) {
    const daveml::VariableInfo& v = program.variable(slot);
    const DavemlFeedback f = slot == track_slot ? DavemlFeedback::cross_track : feedback_of(v);
    if (f == DavemlFeedback::none) {
      if (!given[static_cast<std::size_t>(slot)] && !v.has_default) {
        throw ConfigError(fmt::format(
            "controller: the model {} input '{}' ({}, line {}) has no default, is not fed back and is not set: "
            "give it under controller.set or controller.commands",
            program.file(), v.id, v.name, v.line));
      }
      continue;
    }
    const daveml::SiConversion c = daveml::si_conversion_of(v, "controller: input");
    feeds_.push_back({slot, f, 1.0 / c.scale, c.offset});
  }
  for (int k = 0; k < 4; ++k) {
    int found = -1;
    for (int slot : program.outputs()) {
      if (daveml::same_standard_name(program.variable(slot).name, kOutNames[k])) {
        found = slot;
      }
    }
    if (found < 0) {
      continue;
    }
    const double scale = daveml::si_conversion_of(program.variable(found), "controller: output").scale;
    outs_.push_back({found, k, scale});
  }
  if (outs_.empty()) {
    throw ConfigError(fmt::format(
        "controller: the model {} has no output named elevatorDeflection, aileronDeflection, rudderDeflection or "
        "powerLeverAngle",
        program.file()));
  }
  base_ = data_.values;
}

int DavemlController::find_input(const std::string& id_or_name) const {
  const int slot = daveml::find_variable(model_->program, id_or_name, "controller");
  if (!is_input(model_->program, slot)) {
    throw ConfigError(fmt::format("controller '{}': not an input of the model", id_or_name));
  }
  return slot;
}

void DavemlController::set_input(int slot, double value) {
  data_.values[static_cast<std::size_t>(slot)] = value;
  base_[static_cast<std::size_t>(slot)] = value;
}

void DavemlController::feed(double t, const FlightCondition& fc) {
  for (const Step& s : steps_) {
    if (s.t > t) {
      break;
    }
    data_.values[static_cast<std::size_t>(s.slot)] = s.value;
  }
  const EulerAngles e = calc_euler_from_R_NB(fc.R_NB);
  for (const Feed& f : feeds_) {
    double v = 0.0;
    switch (f.f) {
      case DavemlFeedback::none:
        continue;
      case DavemlFeedback::h:
        v = fc.geo.h;
        break;
      case DavemlFeedback::airspeed:
        v = fc.air.airspeed;
        break;
      case DavemlFeedback::keas:
        v = fc.air.airspeed * std::sqrt(fc.atmosphere.density / kRho0);
        break;
      case DavemlFeedback::alpha:
        v = fc.air.alpha;
        break;
      case DavemlFeedback::beta:
        v = fc.air.beta;
        break;
      case DavemlFeedback::roll:
        v = e.roll;
        break;
      case DavemlFeedback::pitch:
        v = e.pitch;
        break;
      case DavemlFeedback::yaw:
        v = e.yaw;
        break;
      case DavemlFeedback::p:
        v = fc.w_IB_B.x();
        break;
      case DavemlFeedback::q:
        v = fc.w_IB_B.y();
        break;
      case DavemlFeedback::r:
        v = fc.w_IB_B.z();
        break;
      case DavemlFeedback::lat:
        v = fc.geo.lat;
        break;
      case DavemlFeedback::lon:
        v = fc.geo.lon;
        break;
      case DavemlFeedback::mach:
        v = fc.mach;
        break;
      case DavemlFeedback::cross_track: {
        double offset = 0.0;
        for (const auto& [t_s, y] : track_offsets_) {
          if (t_s > t) {
            break;
          }
          offset = y;
        }
        v = -track_sin_ * fc.p_NoBo_N.x() + track_cos_ * fc.p_NoBo_N.y() - offset;
        break;
      }
    }
    data_.values[static_cast<std::size_t>(f.slot)] = (v - f.offset) * f.inv_scale;
  }
}

Controls DavemlController::read_outputs() const {
  Controls u;
  for (const Out& o : outs_) {
    const double v = o.scale * data_.values[static_cast<std::size_t>(o.slot)];
    switch (o.control) {
      case 0:
        u.elevator = v;
        break;
      case 1:
        u.aileron = v;
        break;
      case 2:
        u.rudder = v;
        break;
      default:
        u.throttle = v;
        break;
    }
  }
  return u;
}

Controls DavemlController::calc_controls(double t, const FlightCondition& fc) {
  std::copy(base_.begin(), base_.end(), data_.values.begin());
  feed(t, fc);
  model_->program.evaluate(data_);
  return read_outputs();
}

void DavemlController::reset(const ControllerInput& in) {
  next_sample_ = 0.0;
  held_ = in.fc ? calc_controls(in.t, *in.fc) : initial_;
}

void DavemlController::update(const ControllerInput& in, Controls& u) {
  if (period_ <= 0.0 || in.t + 1e-9 >= next_sample_) {
    held_ = calc_controls(in.t, *in.fc);
    next_sample_ += period_;
  }
  u = held_;
}

DavemlTrimResult trim_daveml(const Model& model, DavemlController& law, const InitialCondition& ic, int slot_a,
                             int slot_b, double tolerance, int max_iterations) {
  DavemlTrimResult r;
  Eigen::Vector3d z(ic.euler.pitch, law.value(slot_a), law.value(slot_b));
  const auto residual = [&](const Eigen::Vector3d& zz, StateVector* state, Controls* controls) {
    InitialCondition c = ic;
    c.euler.pitch = zz[0];
    law.set_input(slot_a, zz[1]);
    law.set_input(slot_b, zz[2]);
    StateVector x = model.make_state(c);
    const FlightCondition fc = model.calc_flight_condition(0.0, x);
    const Controls u = law.calc_controls(0.0, fc);
    x = model.make_state(c, u);
    StateVector xdot(x.size());
    model.calc_derivative(0.0, x, u, StepInputs{}, xdot);
    if (state) *state = x;
    if (controls) *controls = u;
    return Eigen::Vector3d(xdot[StateIndex::kVelocity], xdot[StateIndex::kVelocity + 2], xdot[StateIndex::kRates + 1]);
  };
  for (r.iterations = 0; r.iterations < max_iterations; ++r.iterations) {
    const Eigen::Vector3d f = residual(z, nullptr, nullptr);
    r.residual_norm = f.cwiseAbs().maxCoeff();
    if (!std::isfinite(r.residual_norm)) {
      r.message = "the residual is not finite";
      break;
    }
    if (r.residual_norm <= tolerance) {
      r.converged = true;
      r.message = "trimmed";
      break;
    }
    Eigen::Matrix3d J;
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-6 * std::max(1.0, std::abs(z[k]));
      Eigen::Vector3d zp = z, zm = z;
      zp[k] += h;
      zm[k] -= h;
      J.col(k) = (residual(zp, nullptr, nullptr) - residual(zm, nullptr, nullptr)) / (2 * h);
    }
    const Eigen::Vector3d dz = J.fullPivLu().solve(-f);
    if (!dz.allFinite()) {
      r.message = "the Jacobian is singular";
      break;
    }
    z += dz;
  }
  if (!r.converged && r.message.empty()) {
    r.message = fmt::format("no convergence in {} iterations (residual {})", max_iterations, r.residual_norm);
  }
  (void)residual(z, &r.state, &r.controls);
  r.pitch = z[0];
  r.trim_a = z[1];
  r.trim_b = z[2];
  return r;
}

}  // namespace uavdyn
