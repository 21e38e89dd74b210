#pragma once
/// @file
/// How a scenario starts: its initial state and its control timeline, either from the initial
/// condition as given or from a trim (`initial.trim`).
#include <optional>

#include "uavdyn/analysis/trim.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/sim/control_timeline.hpp"

namespace uavdyn {

struct ScenarioStart {
  StateVector state;                 ///< x0
  ControlTimelineParams controls;    ///< the commands to fly
  std::optional<TrimResult> trim;    ///< the trim, when the scenario starts from one
};

/// Without `initial.trim`: x0 = model.make_state(initial, controls at 0) and the scenario's
/// controls. With it: x0 is the trim's state, and the trim's commands are added to the base
/// commands of the scenario's `controls` (which, like its events, are then offsets from the trim).
/// Throws ConfigError "<file>: initial.trim: the trim did not converge: <reason>" when the trim
/// fails (the flight it asks for does not exist for this airframe).
///
/// With the RK4 integrator the step (the smaller of step_s and the output interval) is checked
/// against the model's modes at x0 (check_rk4_step, uavdyn/analysis/step_stability.hpp): a step
/// at which a decaying mode would grow throws ConfigError "<file>: simulation.step_s = ...: too
/// large for RK4 ..." with the mode and the largest stable step.
ScenarioStart make_scenario_start(const Scenario& scenario, const Model& model);

/// make_scenario_start without the check of the RK4 step (for a caller that steps with a step of
/// its own, such as the Stepper with its step_s, and checks that step itself).
ScenarioStart make_unchecked_start(const Scenario& scenario, const Model& model);

}  // namespace uavdyn
