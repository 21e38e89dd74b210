#pragma once
/// @file
/// A scenario ready to fly: its Model, its start (initial state, trim) and the controller of a
/// run (the open-loop control timeline, or the closed loop of sensors, guidance and autopilot).
/// One ScenarioFlight is immutable and may be shared by threads; each run makes its own
/// controller (make_controller) and flies with it (fly). `uavdyn sim`, Python's simulate and
/// the ensemble all fly a scenario through it.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "uavdyn/autopilot/design.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/loop/daveml_controller.hpp"
#include "uavdyn/loop/navigation.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/io/scenario_start.hpp"
#include "uavdyn/sim/controller.hpp"
#include "uavdyn/sim/log_columns.hpp"
#include "uavdyn/sim/simulator.hpp"

namespace uavdyn {

class ScenarioFlight {
 public:
  /// build_model(scenario, extra_blocks), then make_scenario_start (the trim, the RK4 step
  /// check), then, with an autopilot whose gains are to be designed, the design at the start's
  /// trim (design_autopilot on the trim's transfer-function coefficients). With a DAVE-ML
  /// controller that trims (`controller.trim`), the start's state is that trim's
  /// (loop/daveml_law_trim.hpp). Throws ConfigError as they do, "<file>: autopilot: designed
  /// gains need initial.trim ..." without a trim, and "<file>:<line>: controller.trim: ..." when
  /// the law's trim does not converge.
  explicit ScenarioFlight(const Scenario& scenario, std::vector<std::unique_ptr<StateBlock>> extra_blocks = {});

  const Scenario& scenario() const { return scenario_; }
  const Model& model() const { return *model_; }
  const ScenarioStart& start() const { return start_; }

  /// A new controller for one run: the scenario's control timeline (open loop), the loop of
  /// loop/flight_loop.hpp when the scenario has an autopilot or sensors, or its DAVE-ML law
  /// (loop/daveml_controller.hpp, key `controller`). The sensors' noise seed
  /// is sensor_seed(seed) of the run's seed (the scenario's simulation.seed unless given).
  /// @param navigation a user's estimator for the loop (loop/navigation.hpp); null: by the
  ///        scenario's autopilot.input
  std::unique_ptr<Controller> make_controller(const std::uint64_t* seed = nullptr,
                                              std::unique_ptr<Navigation> navigation = nullptr) const;

  /// The autopilot's params with their gains (given in the file, or designed); meaningful only
  /// when the scenario has an autopilot.
  const AutopilotParams& autopilot_params() const { return autopilot_; }
  /// The design, when the gains were designed.
  const std::optional<AutopilotDesign>& autopilot_design() const { return design_; }
  /// The DAVE-ML law's trim (its second stage), when the scenario's controller trims.
  const std::optional<DavemlTrimResult>& law_trim() const { return law_trim_; }

  /// Seed of the sensors' noise of a run with turbulence seed `seed`: calc_run_seed(seed,
  /// kSensorStream), a stream no run index reaches.
  static std::uint64_t sensor_seed(std::uint64_t seed);
  static constexpr std::uint64_t kSensorStream = 0x53454E534F52ULL;  // "SENSOR"

  /// The log's columns: the model's (sim/log_columns.hpp) then the controller's outputs.
  std::vector<std::string> log_column_names(const Controller& controller, const LogOptions& options = {}) const;
  /// One row of those columns (size log_column_names(...).size()); no allocation.
  void fill_log_row(const Controller& controller, const FlightCondition& fc, const StateVector& x, double* row,
                    const LogOptions& options = {}) const;

  /// Flies one run from the start with `controller` (simulate(), sim/simulator.hpp) and the
  /// scenario's settings, its turbulence seed replaced by `seed` when given.
  SimResult fly(Controller& controller, const SampleSink& sink, const ProgressSink& progress = {},
                const std::atomic<bool>* stop_request = nullptr, const std::uint64_t* seed = nullptr) const;

 private:
  void start_law();  // the DAVE-ML law's params and, with controller.trim, the start's state

  Scenario scenario_;
  std::unique_ptr<Model> model_;  // on the heap: the start and the controllers refer to it
  ScenarioStart start_;
  AutopilotParams autopilot_;
  std::optional<AutopilotDesign> design_;
  std::optional<DavemlControllerParams> law_;  // the DAVE-ML law to fly (its trim values set)
  std::optional<DavemlTrimResult> law_trim_;
  // The model's log columns without and with the component forces (fill_log_row's offset).
  std::size_t model_columns_[2] = {0, 0};
};

}  // namespace uavdyn
