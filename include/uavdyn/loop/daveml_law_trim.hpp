#pragma once
/// @file
/// The start of a flight under a DAVE-ML control law (loop/daveml_controller.hpp) that trims its
/// own trim inputs, as the NESC F-16 check-cases do (NASA/TM-2015-218675; the trim of the F-16
/// documentation in ../shared/refdata/nesc_checkcases/README.md): the pitch angle and two inputs
/// of the law (the F-16's trimmedPilotControl_throttle and trimmedPilotControl_long) solved so that
/// u_dot = w_dot = q_dot = 0 (trim_daveml), in two stages:
///   1. with the law's set values overridden by `first_set` (the F-16: its stability augmentation
///      and autopilot off, the documentation's trim);
///   2. each `from_trim` input set to the value of its variable at that trim (the F-16's airspeed
///      command: the equivalent airspeed of the trim), then the same trim with the law as it is
///      flown, from the first trim's pitch and values. The F-16's LQR acts on deviations from the
///      file's constant trimmedTheta and trimmedAlpha; this stage puts their offsets into the trim
///      inputs, so that the flight starts steady.
/// Commands given as a `change` (DavemlCommandStep) are then changes from the trimmed values.

#include <string>
#include <utility>
#include <vector>

#include "uavdyn/dynamics/initial_condition.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/loop/daveml_controller.hpp"

namespace uavdyn {

/// What a law's trim solves and how (the scenario key `controller.trim`).
struct DavemlLawTrimSpec {
  /// The two inputs solved for with the pitch angle (varID or name).
  std::string input_a, input_b;
  /// Set values of the first stage that differ from the law's (file units).
  std::vector<std::pair<std::string, double>> first_set;
  /// {input, variable}: the input is set to the variable's value at the first trim (file units).
  std::vector<std::pair<std::string, std::string>> from_trim;

  /// Throws ConfigError "<prefix>...": each name an input of `law.model` that may be set (as
  /// DavemlControllerParams::validate), the two trim inputs distinct, each from_trim variable a
  /// variable of the model.
  void validate(const DavemlControllerParams& law, const std::string& prefix = "controller.trim") const;
};

/// The trimmed start: the second stage's result (state, pitch, trim values, the law's commands),
/// the first stage's, and the law's params to fly (`law` with the trim inputs and the from_trim
/// inputs set to their trimmed values, and initial_controls the trim's commands).
struct DavemlLawTrim {
  DavemlTrimResult first;
  DavemlTrimResult result;
  DavemlControllerParams params;
};

/// The two stages at the initial condition `ic` (its position, NED velocity, roll, yaw and body
/// rates; its pitch is the first guess). Never throws for a numerical outcome (result.converged,
/// result.message; a first stage that fails is reported as the result); throws ConfigError for
/// names the spec or the law does not accept.
DavemlLawTrim trim_daveml_law(const Model& model, const DavemlControllerParams& law, const DavemlLawTrimSpec& spec,
                              const InitialCondition& ic);

}  // namespace uavdyn
