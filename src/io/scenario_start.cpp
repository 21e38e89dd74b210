// The initial state and commands of a scenario, from its initial condition or from a trim.

#include "uavdyn/io/scenario_start.hpp"

#include "uavdyn/core/error.hpp"

namespace uavdyn {

ScenarioStart make_scenario_start(const Scenario& scenario, const Model& model) {
  ScenarioStart start;
  start.controls = scenario.controls;
  if (!scenario.initial_trim) {
    start.state = model.make_state(scenario.initial, ControlTimeline(scenario.controls).at(0.0));
    return start;
  }
  TrimResult r = trim(model, *scenario.initial_trim);
  if (!r.converged) {
    throw ConfigError((scenario.file.empty() ? "" : scenario.file + ": ") +
                      "initial.trim: the trim did not converge: " + r.message);
  }
  Controls& base = start.controls.base;
  base.elevator += r.controls.elevator;
  base.aileron += r.controls.aileron;
  base.rudder += r.controls.rudder;
  base.throttle += r.controls.throttle;
  base.flaps += r.controls.flaps;
  // Settle the actuators on the commands at t = 0 (equal to the trim's unless an event starts at 0).
  start.state = r.state;
  model.settle_extra_states(0.0, ControlTimeline(start.controls).at(0.0), start.state);
  start.trim = std::move(r);
  return start;
}

}  // namespace uavdyn
