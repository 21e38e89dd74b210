#include "uavdyn/assembly/scenario_flight.hpp"

#include <fmt/format.h>

#include <string>

#include "uavdyn/analysis/transfer_functions.hpp"
#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/autopilot/linear_check.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/env/turbulence_noise.hpp"
#include "uavdyn/loop/daveml_law_trim.hpp"
#include "uavdyn/loop/flight_loop.hpp"
#include "uavdyn/sim/control_timeline.hpp"

namespace uavdyn {

namespace {

/// autopilot.input = sensors navigates on the gyro, the baro, the pitot and the GPS
/// (SensorNavigation, uavdyn/loop/navigation.hpp): a disabled one would be read as zeros, so it is
/// an error at its key.
void check_navigation_sensors(const Scenario& s) {
  const SensorSuiteParams& p = *s.loop.sensors;
  const struct {
    bool enabled;
    const char* name;
    const char* reads;
  } needed[] = {{p.gyro.enabled, "gyro", "the body rates p, q, r"},
                {p.baro.enabled, "baro", "the height"},
                {p.pitot.enabled, "pitot", "the airspeed"},
                {p.gps.enabled, "gps", "the position, course and ground speed"}};
  for (const auto& n : needed) {
    if (!n.enabled) {
      throw ConfigError(fmt::format("{}sensors.{}.enabled = false: autopilot.input = sensors navigates on {} of "
                                    "this sensor; enable it, or use autopilot.input: truth",
                                    scenario_location(s, std::string("sensors.") + n.name), n.name, n.reads));
    }
  }
}

}  // namespace

ScenarioFlight::ScenarioFlight(const Scenario& scenario, std::vector<std::unique_ptr<StateBlock>> extra_blocks)
    : scenario_(scenario),
      model_(std::make_unique<Model>(build_model(scenario, std::move(extra_blocks)))),
      start_(make_scenario_start(scenario_, *model_)) {
  LogOptions with_forces;
  with_forces.component_forces = true;
  model_columns_[0] = uavdyn::log_column_names(*model_, LogOptions{}).size();
  model_columns_[1] = uavdyn::log_column_names(*model_, with_forces).size();
  if (scenario_.controller) {
    start_law();
  }
  const std::optional<AutopilotConfig>& ap = scenario_.loop.autopilot;
  if (!ap) {
    return;
  }
  autopilot_ = ap->params;
  // The messages name the file and line of the key they are about (scenario_location: "" for a
  // scenario built in code, the file alone when the key has no line).
  const Scenario& s = scenario_;
  if (ap->input == LoopInput::sensors && s.loop.sensors) {
    check_navigation_sensors(s);
  }
  if (ap->design) {
    if (!start_.trim) {
      throw ConfigError(scenario_location(s, "autopilot.design") +
                        "autopilot.design: designed gains need initial.trim (the flight the design linearizes "
                        "about); give the gains, or start from a trim");
    }
    const double airspeed = start_.trim->get(TrimVariable::airspeed);
    try {
      design_ = design_autopilot(*model_, *start_.trim, *ap->design, autopilot_.limits);
    } catch (const ConfigError& e) {  // a loop that cannot be designed at this trim: say which file
      throw ConfigError(scenario_location(s, "autopilot.design") + e.what() + " (designed at initial.trim, Va = " +
                        std::to_string(airspeed) + " m/s)");
    }
    if (autopilot_.lateral == AutopilotLateral::sideslip && !design_->sideslip_designed) {
      throw ConfigError(scenario_location(s, "autopilot.lateral") +
                        "autopilot.lateral = sideslip: the airframe has no rudder authority (a_beta2 = 0) to design "
                        "the sideslip loop with; use yaw_damper");
    }
    autopilot_.gains = design_->gains;
  }
  if (start_.trim) {
    try {
      check_inner_loops(*model_, *start_.trim, autopilot_);
    } catch (const ConfigError& e) {
      throw ConfigError(scenario_location(s, ap->design ? "autopilot.design" : "autopilot.gains") + e.what());
    }
  }
}

void ScenarioFlight::start_law() {
  const ScenarioController& c = *scenario_.controller;
  if (!c.trim) {
    law_ = c.law;
    law_->initial_controls = start_.trim ? start_.trim->controls : start_.controls.base;
    return;
  }
  DavemlLawTrim t = trim_daveml_law(*model_, c.law, *c.trim, scenario_.initial);
  if (!t.result.converged) {
    throw ConfigError(scenario_location(scenario_, "controller.trim") +
                      "controller.trim: the law's trim did not converge: " + t.result.message);
  }
  start_.state = t.result.state;
  law_ = std::move(t.params);
  law_trim_ = std::move(t.result);
}

std::uint64_t ScenarioFlight::sensor_seed(std::uint64_t seed) { return calc_run_seed(seed, kSensorStream); }

std::unique_ptr<Controller> ScenarioFlight::make_controller(const std::uint64_t* seed,
                                                            std::unique_ptr<Navigation> navigation) const {
  if (law_) {
    return std::make_unique<DavemlController>(*law_);
  }
  const FlightLoopConfig& loop = scenario_.loop;
  if (!loop.autopilot && !loop.sensors) {
    return std::make_unique<ScheduleController>(ControlTimeline(start_.controls));
  }
  const Controls trim = start_.trim ? start_.trim->controls : start_.controls.base;
  const std::uint64_t run_seed = seed != nullptr ? *seed : scenario_.simulation.seed;
  return std::make_unique<FlightLoop>(*model_, loop, autopilot_, trim, start_.controls, sensor_seed(run_seed),
                                      std::move(navigation));
}

std::vector<std::string> ScenarioFlight::log_column_names(const Controller& controller,
                                                          const LogOptions& options) const {
  std::vector<std::string> names = uavdyn::log_column_names(*model_, options);
  const std::vector<std::string> own = controller.output_names();
  names.insert(names.end(), own.begin(), own.end());
  return names;
}

void ScenarioFlight::fill_log_row(const Controller& controller, const FlightCondition& fc, const StateVector& x,
                                  double* row, const LogOptions& options) const {
  uavdyn::fill_log_row(*model_, fc, x, row, options);
  if (controller.output_count() > 0) {
    // The model's columns first; their count is fixed by the model and the options.
    controller.calc_outputs(row + model_columns_[options.component_forces ? 1 : 0]);
  }
}

SimResult ScenarioFlight::fly(Controller& controller, const SampleSink& sink, const ProgressSink& progress,
                              const std::atomic<bool>* stop_request, const std::uint64_t* seed) const {
  SimSettings settings = scenario_.simulation;
  if (seed != nullptr) {
    settings.seed = *seed;
  }
  return simulate(*model_, start_.state, settings, controller, sink, progress, stop_request);
}

}  // namespace uavdyn
