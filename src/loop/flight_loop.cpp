#include "uavdyn/loop/flight_loop.hpp"

#include <cmath>

#include "uavdyn/core/error.hpp"

namespace uavdyn {

namespace {

std::unique_ptr<Navigation> default_navigation(LoopInput input) {
  if (input == LoopInput::sensors) {
    return std::make_unique<SensorNavigation>();
  }
  return std::make_unique<TruthNavigation>(TruthNavigationMode::autopilot);
}

void append(std::vector<std::string>& names, const std::vector<std::string>& more) {
  names.insert(names.end(), more.begin(), more.end());
}

}  // namespace

void FlightLoopConfig::validate(const std::string& prefix) const {
  if (autopilot && !mission) {
    throw ConfigError(prefix + "autopilot: needs a mission section (the waypoints or commands it flies)");
  }
  if (mission && !autopilot) {
    throw ConfigError(prefix + "mission: needs an autopilot section (the loop that flies it)");
  }
  if (input() == LoopInput::sensors && !sensors) {
    throw ConfigError(prefix + "autopilot.input = sensors: needs a sensors section");
  }
}

FlightLoop::FlightLoop(const Model& model, const FlightLoopConfig& config, const AutopilotParams& autopilot,
                       const Controls& trim, const ControlTimelineParams& open_loop, std::uint64_t sensor_seed,
                       std::unique_ptr<Navigation> navigation)
    : model_(model),
      trim_(trim),
      sensor_seed_(sensor_seed),
      open_loop_(open_loop),
      navigation_(navigation ? std::move(navigation) : default_navigation(config.input())),
      held_(trim) {
  config.validate();
  if (config.sensors) {
    sensors_.emplace(*config.sensors, model_);
    if (config.sensors->has_seed) {  // the file's own seed: the same sensor noise in every run
      sensor_seed_ = config.sensors->seed;
    }
  }
  if (config.autopilot) {
    guidance_.emplace(*config.mission);
    autopilot_.emplace(autopilot);
  } else {
    trim_ = open_loop_.at(0.0);
  }
}

FlightLoop::~FlightLoop() = default;

void FlightLoop::reset(const ControllerInput& in) {
  if (in.x == nullptr || in.fc == nullptr) {
    throw ConfigError("FlightLoop::reset: the loop needs the state and its flight condition");
  }
  held_ = trim_;
  if (sensors_) {
    calc_sensor_truth(model_, in.t, *in.x, held_, *in.fc, truth_);
    sensors_->reset(sensor_seed_, truth_);
  }
  next_sample_ = 0;
  if (!autopilot_) {
    return;
  }
  navigation_->update(in, sensors_ ? &sensors_->readings() : nullptr, nav_);
  guidance_->reset(nav_.guidance);
  guidance_->update(nav_.guidance, guidance_out_);  // the commands of the first sample, for the log at t0
  commands_ = AutopilotCommands{guidance_out_.course, guidance_out_.height, guidance_out_.airspeed,
                                guidance_out_.roll_ff};
  autopilot_->reset(nav_.autopilot, trim_);
}

void FlightLoop::run_autopilot(const ControllerInput& in) {
  navigation_->update(in, sensors_ ? &sensors_->readings() : nullptr, nav_);
  guidance_->update(nav_.guidance, guidance_out_);
  commands_.course = guidance_out_.course;
  commands_.height = guidance_out_.height;
  commands_.airspeed = guidance_out_.airspeed;
  commands_.roll_ff = guidance_out_.roll_ff;
  autopilot_->update(nav_.autopilot, commands_, held_);
}

void FlightLoop::update(const ControllerInput& in, Controls& u) {
  if (sensors_) {
    // The accelerometer feels the forces of the controls held over the step that just ended: the
    // wrench only when it samples, the angular acceleration only off the CG.
    if (sensors_->reads_forces(in.t)) {
      calc_sensor_truth(model_, in.t, *in.x, held_, *in.fc, truth_, sensors_->reads_angular_acceleration());
    } else {
      truth_.t = in.t;
      truth_.fc = in.fc;
    }
    sensors_->sample(truth_);
  }
  if (!autopilot_) {
    held_ = open_loop_.at(in.t);
  } else {
    const double period = autopilot_->period();
    if (in.t >= static_cast<double>(next_sample_) * period - 1e-9) {
      run_autopilot(in);
      // The next sample time after t: a step longer than the period skips samples, none runs twice.
      next_sample_ = static_cast<long>(std::floor(in.t / period + 1e-9)) + 1;
    }
  }
  u = held_;
}

int FlightLoop::output_count() const {
  int n = sensors_ ? sensors_->output_count() : 0;
  if (autopilot_) {
    n += guidance_->output_count() + autopilot_->output_count();
  }
  return n;
}

std::vector<std::string> FlightLoop::output_names() const {
  std::vector<std::string> names;
  if (autopilot_) {
    append(names, guidance_->output_names());
    append(names, autopilot_->output_names());
  }
  if (sensors_) {
    append(names, sensors_->output_names());
  }
  return names;
}

void FlightLoop::calc_outputs(double* out) const {
  if (autopilot_) {
    guidance_->calc_outputs(out);
    out += guidance_->output_count();
    autopilot_->calc_outputs(out);
    out += autopilot_->output_count();
  }
  if (sensors_) {
    sensors_->calc_outputs(out);
  }
}

}  // namespace uavdyn
