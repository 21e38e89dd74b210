// sim: run settings, simulate() into one growing buffer handed to NumPy without a copy, and the
// Stepper (uavdyn/sim/stepper.hpp) for control loops closed in Python.
#include <fmt/format.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "uavdyn/analysis/step_stability.hpp"
#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/assembly/scenario_flight.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/core/limits.hpp"
#include "uavdyn/dynamics/validate_controls.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/io/scenario_start.hpp"
#include "uavdyn/loop/navigation.hpp"
#include "uavdyn/sim/control_timeline.hpp"
#include "uavdyn/sim/log_columns.hpp"
#include "uavdyn/sim/simulator.hpp"
#include "uavdyn/sim/stepper.hpp"

namespace uavdyn::python {

namespace {

const char* integrator_name(IntegratorKind k) { return k == IntegratorKind::rk4 ? "rk4" : "dp45"; }

IntegratorKind integrator_of(const std::string& name) {
  if (name == "rk4") {
    return IntegratorKind::rk4;
  }
  if (name == "dp45") {
    return IntegratorKind::dp45;
  }
  throw ConfigError(fmt::format("integrator = {}: must be one of rk4, dp45", name));
}

/// Rows to reserve for a run: the samples it will log when it completes, capped so that a long run
/// grows its buffer instead of reserving gigabytes up front.
std::size_t expected_rows(const SimSettings& s) {
  const double n = std::floor(s.duration / s.output_interval) + 2.0;
  return static_cast<std::size_t>(std::clamp(n, 2.0, 1.0e6));
}

/// The rows recorded so far as an (rows, columns) array that owns them.
py::array_t<double> rows_array(std::vector<double>&& rows, std::size_t columns) {
  const auto n = static_cast<py::ssize_t>(rows.size() / columns);
  return array_owning(std::move(rows), {n, static_cast<py::ssize_t>(columns)});
}

py::list names_list(const std::vector<std::string>& names) {
  py::list l;
  for (const std::string& n : names) {
    l.append(n);
  }
  return l;
}

/// simulate() of a scenario: the log as one (samples, columns) array and the outcome.
py::dict simulate_scenario(const Scenario& scenario, const py::object& controls) {
  // Python may have changed scenario.simulation since it was loaded: its own rules first, so that a
  // NaN step is "must be finite" rather than a failed stability check of make_scenario_start.
  scenario.simulation.validate();
  if (!controls.is_none() && (scenario.loop.autopilot || scenario.loop.sensors || scenario.controller)) {
    throw ConfigError(scenario.file + ": controls: the scenario has an autopilot, sensors or a controller, which "
                                      "make the controls of every step; give controls=None to fly them");
  }
  const ScenarioFlight flight(scenario);
  const Model& model = flight.model();
  const std::unique_ptr<Controller> loop = flight.make_controller();
  const LogOptions log_options{scenario.component_forces};  // key output.component_forces
  const std::vector<std::string> columns = flight.log_column_names(*loop, log_options);
  const std::size_t n_columns = columns.size();
  std::vector<double> rows;
  rows.reserve(expected_rows(scenario.simulation) * n_columns);
  const SampleSink sink = [&](const FlightCondition& fc, const StateVector& x) {
    const std::size_t at = rows.size();
    rows.resize(at + n_columns);
    flight.fill_log_row(*loop, fc, x, rows.data() + at, log_options);
  };
  SimResult result;
  // The initial state (from the trim when the scenario starts from one), with the actuators
  // settled at the first commands.
  const ScenarioStart& start = flight.start();
  auto initial_state = [&](const Controls& u0) {
    StateVector x0 = start.state;
    model.settle_extra_states(0.0, u0, x0);
    return x0;
  };
  if (controls.is_none()) {
    // The scenario's own commands (key `controls`) or its loop, as `uavdyn sim` flies them.
    py::gil_scoped_release nogil;
    result = flight.fly(*loop, sink);
  } else if (py::isinstance<Controls>(controls)) {
    const Controls u = controls.cast<Controls>();
    validate_controls(u, "controls");
    const StateVector x0 = initial_state(u);
    py::gil_scoped_release nogil;
    result = simulate(model, x0, scenario.simulation, [u](double) { return u; }, sink);
  } else {
    if (!PyCallable_Check(controls.ptr())) {
      throw py::type_error("controls must be None, a uavdyn.Controls or a callable t_s -> Controls");
    }
    // Called at the start of every integration step, with the GIL (a Python function).
    const ControlSchedule schedule = [&controls](double t) {
      const py::object u = controls(t);
      if (!py::isinstance<Controls>(u)) {
        throw py::type_error(fmt::format("controls(t_s) must return a uavdyn.Controls, got {}",
                                         py::str(py::type::of(u)).cast<std::string>()));
      }
      const Controls c = u.cast<Controls>();
      try {
        validate_controls(c, "controls(t_s)");
      } catch (const ConfigError& e) {
        throw ConfigError(fmt::format("{} (returned for t_s = {})", e.what(), t));
      }
      return c;
    };
    const StateVector x0 = initial_state(schedule(0.0));
    result = simulate(model, x0, scenario.simulation, schedule, sink);
  }
  py::dict out;
  out["data"] = rows_array(std::move(rows), n_columns);
  out["columns"] = names_list(columns);
  out["reason"] = to_string(result.reason);
  out["message"] = result.message;
  out["t_end_s"] = result.t_end;
  out["steps"] = result.steps;
  out["samples"] = result.samples;
  return out;
}

/// The rule of make_scenario_start (uavdyn/io/scenario_start.hpp) for the stepper's own step: a
/// step at which a decaying mode of the model at x0 would grow is an error, not a run that
/// "completes" with an absurd state (check_rk4_step, uavdyn/analysis/step_stability.hpp).
void require_stable_step(const Model& model, const StateVector& x0, const Controls& u0, double h) {
  const Rk4StepCheck check = check_rk4_step(model, x0, u0, h);
  if (check.stable) {
    return;
  }
  const std::complex<double> l = check.eigenvalue;
  throw ConfigError(fmt::format(
      "stepper.step_s = {}: too large for RK4 with this model: its mode of eigenvalue {:.4g}{:+.4g}i 1/s (time "
      "constant {:.3g} s) would grow at this step instead of decaying; the largest stable step is {:.3g} s",
      h, l.real(), l.imag(), 1.0 / std::abs(l), check.largest_stable_step));
}

/// A Stepper with the Model it flies (built from a scenario) and an optional log.
class ScenarioStepper {
 public:
  /// Starts with the scenario's commands at t = 0 (key `controls`), the actuators settled at them.
  ScenarioStepper(const Scenario& scenario, std::optional<double> step_s)
      : model_(std::make_unique<const Model>(build_model(scenario))),
        start_(make_unchecked_start(scenario, *model_)),  // the step checked below is step_s
        u0_(first_commands(start_.controls)),
        x0_(start_.state),
        stepper_(*model_, x0_, settings_of(scenario.simulation, step_s)),
        log_options_{scenario.component_forces},
        columns_(log_column_names(*model_, log_options_)),
        state_names_(model_->state_names()) {
    require_stable_step(*model_, x0_, u0_, stepper_.settings().step);
    stepper_.set_controls(u0_);
    stepper_.reset(x0_);  // the flight condition with those controls
  }

  void reset(const std::optional<Array>& state, double t0) {
    if (state) {
      stepper_.reset(to_state(*state), t0);
    } else {
      stepper_.reset(x0_, t0);
    }
    log_.clear();
  }

  bool step(long n) {
    if (n < 1) {
      throw py::value_error(fmt::format("n = {}: must be >= 1", n));
    }
    if (static_cast<double>(n) > kMaxRunSteps) {
      throw py::value_error(fmt::format("n = {}: must be <= {} (the most steps of one run, core/limits.hpp)", n,
                                        kMaxRunSteps));
    }
    if (n == 1) {
      return stepper_.step();
    }
    py::gil_scoped_release nogil;  // worth it for a batch of steps
    stepper_.step_many(n);
    return !stepper_.stopped();
  }

  void record() {
    const std::size_t at = log_.size();
    log_.resize(at + columns_.size());
    fill_log_row(*model_, stepper_.flight_condition(), stepper_.x(), log_.data() + at, log_options_);
  }

  py::tuple log() const {
    std::vector<double> copy = log_;
    return py::make_tuple(rows_array(std::move(copy), columns_.size()), names_list(columns_));
  }

  /// The navigation solution of the true state (loop/navigation.hpp TruthNavigation), as the
  /// scenario's loop with autopilot.input = truth makes it.
  py::tuple navigation() const {
    const ControllerInput in{stepper_.t(), &stepper_.x(), &stepper_.flight_condition()};
    NavigationSolution nav;
    TruthNavigation().update(in, nullptr, nav);
    return py::make_tuple(nav.autopilot, nav.guidance);
  }

  py::array_t<double> state() const { return vector_array(stepper_.x()); }
  py::array_t<double> initial_state() const { return vector_array(x0_); }
  const Stepper& stepper() const { return stepper_; }
  Stepper& stepper() { return stepper_; }
  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::string>& state_names() const { return state_names_; }

 private:
  /// The scenario's commands at t = 0, with the throttle limited to [0, 1]: the timeline's events may
  /// push it past its range, which the throttle actuator (limits within [0, 1]) saturates in `uavdyn
  /// sim`; set_controls() rejects such a throttle, so it is limited here first, with the same effect.
  static Controls first_commands(const ControlTimelineParams& timeline) {
    Controls u = ControlTimeline(timeline).at(0.0);
    u.throttle = std::clamp(u.throttle, 0.0, 1.0);
    return u;
  }

  static StepperSettings settings_of(const SimSettings& sim, std::optional<double> step_s) {
    StepperSettings s = StepperSettings::from(sim);
    if (step_s) {
      s.step = *step_s;
    }
    return s;
  }

  StateVector to_state(const Array& a) const {
    const py::ssize_t n = rows_of(a, "state");
    if (n != model_->state_count()) {
      throw ConfigError(
          fmt::format("stepper: the state has {} entries, the model needs {}", n, model_->state_count()));
    }
    StateVector x(n);
    const double* p = a.data();
    for (py::ssize_t i = 0; i < n; ++i) {
      x[i] = p[i];
    }
    return x;
  }

  static py::array_t<double> vector_array(const StateVector& x) {
    py::array_t<double> a = new_array({x.size()});
    std::copy(x.data(), x.data() + x.size(), a.mutable_data());
    return a;
  }

  std::unique_ptr<const Model> model_;
  ScenarioStart start_;
  Controls u0_;
  StateVector x0_;
  Stepper stepper_;
  LogOptions log_options_;
  std::vector<std::string> columns_;
  std::vector<std::string> state_names_;
  std::vector<double> log_;
};

}  // namespace

void bind_sim_settings(py::module_& m) {
  py::class_<SimSettings>(m, "SimSettings",
                          "Run settings of a scenario (uavdyn::SimSettings): keys `simulation` and "
                          "`output.rate_hz` of the file. Times in s.")
      .def(py::init<>())
      .def_readwrite("duration_s", &SimSettings::duration, "end time (s), > 0")
      .def_property(
          "integrator", [](const SimSettings& s) { return integrator_name(s.integrator); },
          [](SimSettings& s, const std::string& name) { s.integrator = integrator_of(name); },
          "'rk4' (fixed step step_s) or 'dp45' (adaptive, rtol/atol, largest step step_s)")
      .def_readwrite("step_s", &SimSettings::step, "RK4 step; DP45 largest step (s), > 0")
      .def_readwrite("rtol", &SimSettings::rtol, "DP45 relative tolerance (-)")
      .def_readwrite("atol", &SimSettings::atol, "DP45 absolute tolerance (state units)")
      .def_readwrite("output_interval_s", &SimSettings::output_interval,
                     "time between logged samples (s) = 1 / output.rate_hz")
      .def_readwrite("stop_at_ground", &SimSettings::stop_at_ground, "key stop.at_ground")
      .def_readwrite("ground_height_m", &SimSettings::ground_height,
                     "stop when the height above the ellipsoid falls below this (m); key stop.min_h_m")
      .def("validate", [](const SimSettings& s) { s.validate(); },
           "Raises ConfigError naming the key, the value and the rule.")
      .def("__repr__", [](const SimSettings& s) {
        return fmt::format("SimSettings(duration_s={}, integrator='{}', step_s={}, output_interval_s={})",
                           s.duration, integrator_name(s.integrator), s.step, s.output_interval);
      });
}

void bind_sim(py::module_& m) {
  m.def("_simulate", &simulate_scenario, py::arg("scenario"), py::arg("controls") = py::none(),
        "simulate() of a scenario's model from its initial state, with the scenario's commands (key "
        "`controls`) when controls is None, else a Controls held constant or a function t_s -> Controls (each "
        "command finite, throttle in [0, 1]: ConfigError otherwise). Returns a dict: data (samples, "
        "columns) float64 array owning the log, columns (names of log_columns.hpp), reason, message, "
        "t_end_s, steps, samples. Use uavdyn.simulate, which wraps it in a SimulationResult.");
  m.def(
      "log_column_names",
      [](const Scenario& s) { return log_column_names(build_model(s), LogOptions{s.component_forces}); },
      py::arg("scenario"),
      "Names of the log columns of a scenario's model (the CSV header of `uavdyn sim`).");
  m.def(
      "state_names", [](const Scenario& s) { return build_model(s).state_names(); }, py::arg("scenario"),
      "Names of the state vector entries of a scenario's model (dynamics/state.hpp layout).");

  py::class_<ScenarioStepper>(m, "Stepper",
                              "Fixed-step RK4 simulation of a scenario advanced from Python "
                              "(uavdyn::Stepper): set the controls, step, read the state and the air "
                              "data. Each step is simulate()'s RK4 step with the controls held over it; "
                              "stop rules: ground, nonfinite, atmosphere_range (no end time).")
      .def(py::init<const Scenario&, std::optional<double>>(), py::arg("scenario"), py::kw_only(),
           py::arg("step_s") = py::none(),
           "Builds the scenario's model and starts at its initial state at t = 0, holding the scenario's "
           "commands at t = 0 (key `controls`) until set_controls. step_s (s) defaults to "
           "scenario.simulation.step_s; the stop rules are the scenario's (stop.at_ground, stop.min_h_m). "
           "ConfigError for a bad step: not finite, <= 0, outside [1e-6, 10] s, or too large for RK4 with "
           "this model (a decaying mode at the start would grow; uavdyn/analysis/step_stability.hpp).")
      .def("reset", &ScenarioStepper::reset, py::arg("state") = py::none(), py::kw_only(), py::arg("t_s") = 0.0,
           "Restarts at `state` ((n,) array in the layout of state_names; default: the scenario's "
           "initial state) at time t_s (s); clears the stop and the recorded log; keeps the controls. ConfigError "
           "(and the run goes on unchanged) for a state of the wrong size, a NaN or infinite entry, an attitude "
           "quaternion that is not unit within 1e-6, or a t_s that is not finite or beyond 1e9 s; a state "
           "outside the atmosphere's range stops the run at once (reason 'atmosphere_range').")
      .def("set_controls", [](ScenarioStepper& s, const Controls& u) { s.stepper().set_controls(u); },
           py::arg("controls"),
           "Sets the controls held constant over the following steps. ConfigError (the controls unchanged) "
           "unless every command is finite and the throttle in [0, 1]; a surface command beyond its "
           "actuator's limits is saturated there (flight_condition.deflections shows the effective value).")
      .def_property(
          "controls", [](const ScenarioStepper& s) { return s.stepper().controls(); },
          [](ScenarioStepper& s, const Controls& u) { s.stepper().set_controls(u); },
          "the controls held over the next steps (a copy: assign a Controls to change them; checked as "
          "set_controls)")
      .def("step", &ScenarioStepper::step, py::arg("n") = 1,
           "Takes n RK4 steps, 1 <= n <= 1e9 (fewer if a stop rule ends the run). Returns True while the run "
           "goes on, False once it has stopped (see reason and message).")
      .def("record", &ScenarioStepper::record,
           "Appends the current state to the log as one row of the simulate() columns.")
      .def("_log", &ScenarioStepper::log, "(rows, columns) array of the recorded rows and the column names")
      .def("navigation", &ScenarioStepper::navigation,
           "The true state as the closed loop's navigation gives it (loop/navigation.hpp TruthNavigation, "
           "autopilot.input = truth): a tuple (AutopilotInput, GuidanceInput) at t_s: Euler angles, course "
           "atan2(v_E, v_N), body rates w_IB_B, height, airspeed, sideslip, ground speed, position from No "
           "and the wind, from flight_condition.")
      .def_property_readonly("t_s", [](const ScenarioStepper& s) { return s.stepper().t(); },
                             "time of the current state (s)")
      .def_property_readonly("steps", [](const ScenarioStepper& s) { return s.stepper().steps(); },
                             "steps taken since the last reset")
      .def_property_readonly("step_s", [](const ScenarioStepper& s) { return s.stepper().settings().step; },
                             "the RK4 step (s)")
      .def_property_readonly("state", &ScenarioStepper::state,
                             "the current state, a new (n,) float64 array in the layout of state_names")
      .def_property_readonly("initial_state", &ScenarioStepper::initial_state,
                             "the scenario's initial state (n,)")
      .def_property_readonly("state_names", &ScenarioStepper::state_names, "names of the state entries")
      .def_property_readonly("column_names", &ScenarioStepper::columns, "names of the log columns")
      .def_property_readonly("air_data", [](const ScenarioStepper& s) { return s.stepper().flight_condition().air; },
                             "airspeed (m/s), alpha and beta (rad) of the current state (AirData)")
      .def_property_readonly(
          "flight_condition", [](const ScenarioStepper& s) { return s.stepper().flight_condition(); },
          "everything derived from the current state (FlightCondition, a copy)")
      .def_property_readonly("stopped", [](const ScenarioStepper& s) { return s.stepper().stopped(); },
                             "True once a stop rule has ended the run")
      .def_property_readonly(
          "reason",
          [](const ScenarioStepper& s) -> py::object {
            if (!s.stepper().stopped()) {
              return py::none();
            }
            return py::str(to_string(s.stepper().reason()));
          },
          "None while running, else 'ground', 'nonfinite' or 'atmosphere_range'")
      .def_property_readonly("message", [](const ScenarioStepper& s) { return s.stepper().message(); },
                             "how the run stopped (simulate()'s sentence); '' while running");
}

}  // namespace uavdyn::python
