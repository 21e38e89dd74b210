// ensemble: monte_carlo(), runs [first, first + runs) of a scenario's Monte Carlo section
// (uavdyn/ensemble/ensemble.hpp) as NumPy columns, and the summary record as a dict.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <thread>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "record_dict.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/core/limits.hpp"
#include "uavdyn/ensemble/ensemble.hpp"
#include "uavdyn/core/closest_name.hpp"
#include "uavdyn/ensemble/ensemble_report.hpp"
#include "uavdyn/ensemble/trajectories.hpp"

namespace uavdyn::python {

namespace {

/// A (N,) array of `column(run)` over the runs.
template <class T, class Column>
py::array_t<T> column_array(const std::vector<RunRecord>& runs, Column&& column) {
  py::array_t<T> a(static_cast<py::ssize_t>(runs.size()));
  T* out = a.mutable_data();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    out[i] = column(runs[i]);
  }
  return a;
}

/// The runs table in the order of runs.csv's columns: run (int64), seed (uint64), every drawn
/// value by its path, reason and message (lists of str), t_end_s, steps (int64), every metric.
py::dict runs_dict(const EnsembleResult& r) {
  py::dict d;
  d["run"] = column_array<std::int64_t>(r.runs, [](const RunRecord& x) { return static_cast<std::int64_t>(x.run); });
  d["seed"] = column_array<std::uint64_t>(r.runs, [](const RunRecord& x) { return x.seed; });
  for (std::size_t j = 0; j < r.value_names.size(); ++j) {
    d[py::str(r.value_names[j])] = column_array<double>(r.runs, [j](const RunRecord& x) { return x.values[j]; });
  }
  py::list reason, message;
  for (const RunRecord& x : r.runs) {
    reason.append(x.reason);
    message.append(x.message);
  }
  d["reason"] = reason;
  d["message"] = message;
  d["t_end_s"] = column_array<double>(r.runs, [](const RunRecord& x) { return x.t_end; });
  d["steps"] = column_array<std::int64_t>(r.runs, [](const RunRecord& x) { return static_cast<std::int64_t>(x.steps); });
  for (std::size_t j = 0; j < r.metric_names.size(); ++j) {
    d[py::str(r.metric_names[j])] = column_array<double>(r.runs, [j](const RunRecord& x) { return x.metrics[j]; });
  }
  return d;
}

/// The `trajectories` argument: None or False (none), True (the CLI's defaults), or a dict with
/// any of columns (list of str: --trajectory-columns), every_sample (int: --trajectory-every) and
/// every_run (int: --trajectory-every-run). ConfigError for anything else.
std::optional<TrajectoryOptions> trajectory_options(const py::object& arg) {
  if (arg.is_none() || (py::isinstance<py::bool_>(arg) && !arg.cast<bool>())) {
    return std::nullopt;
  }
  TrajectoryOptions t;
  if (py::isinstance<py::bool_>(arg)) {
    return t;
  }
  if (!py::isinstance<py::dict>(arg)) {
    throw ConfigError(fmt::format("monte_carlo: trajectories = {}: must be None, True or a dict of columns, "
                                  "every_sample, every_run",
                                  py::repr(arg).cast<std::string>()));
  }
  const std::vector<std::string> keys = {"columns", "every_sample", "every_run"};
  for (const auto& [key, value] : arg.cast<py::dict>()) {
    const std::string k = py::str(key).cast<std::string>();
    try {
      if (k == "columns") {
        if (py::isinstance<py::str>(value)) {
          throw py::cast_error("a str");  // a list of names, never one string's characters
        }
        t.columns = value.cast<std::vector<std::string>>();
      } else if (k == "every_sample" || k == "every_run") {
        if (py::isinstance<py::bool_>(value) || !py::isinstance<py::int_>(value)) {
          throw py::cast_error("not an int");
        }
        long long v = 0;
        bool in_range = false;
        try {
          v = value.cast<long long>();
          in_range = v >= 1 && v <= 1000000000;
        } catch (const py::cast_error&) {  // beyond 64 bits
        }
        if (!in_range) {
          throw ConfigError(fmt::format("monte_carlo: trajectories[\"{}\"] = {}: must be in [1, 10^9]", k,
                                        py::repr(value).cast<std::string>()));
        }
        (k == "every_sample" ? t.every_sample : t.every_run) = static_cast<long>(v);
      } else {
        const auto near = find_closest_name(k, keys);
        throw ConfigError(fmt::format("monte_carlo: trajectories: unknown key '{}'{} (keys: columns, every_sample, "
                                      "every_run)",
                                      k, near ? fmt::format(" (did you mean '{}'?)", *near) : ""));
      }
    } catch (const py::cast_error&) {
      throw ConfigError(fmt::format("monte_carlo: trajectories[\"{}\"] = {}: must be {}", k,
                                    py::repr(value).cast<std::string>(),
                                    k == "columns" ? "a list of log column names" : "an int"));
    }
  }
  return t;
}

/// The saved trajectories as the HDF5 file of `uavdyn mc --trajectories` holds them: its
/// datasets (trajectories, run, samples) and attributes (columns, format, complete, first,
/// runs_requested, every_sample, every_run, base_seed) under the same names.
py::dict trajectories_dict(TrajectorySet& set, const EnsembleResult& result) {
  TrajectorySet::Cube c = set.take_cube();
  py::array_t<double> cube({static_cast<py::ssize_t>(c.runs), static_cast<py::ssize_t>(c.samples),
                            static_cast<py::ssize_t>(c.columns)});
  std::copy(c.values.begin(), c.values.end(), cube.mutable_data());
  const auto int64s = [](const std::vector<long>& v) {
    py::array_t<std::int64_t> a(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
  };
  py::dict d;
  d["trajectories"] = cube;
  d["columns"] = set.plan().columns();
  d["run"] = int64s(c.run);
  d["samples"] = int64s(c.samples_per_run);
  d["format"] = "uavdyn-trajectories 1";
  d["complete"] = result.complete ? 1 : 0;
  d["first"] = set.first();
  d["runs_requested"] = set.runs();
  d["every_sample"] = set.plan().every_sample();
  d["every_run"] = set.plan().every_run();
  d["base_seed"] = result.base_seed;
  return d;
}

py::dict monte_carlo(const py::object& scenario_path, std::optional<long> runs, std::optional<long> threads,
                     long first, const py::object& trajectories) {
  // Each argument checked here, so that the error names the Python keyword.
  if (runs && (*runs < 1 || *runs > kMaxEnsembleRuns)) {
    throw ConfigError(fmt::format("monte_carlo: runs = {}: must be in [1, {}] (None: monte_carlo.runs of the scenario; "
                                  "fly a larger study in slices with first)",
                                  *runs, kMaxEnsembleRuns));
  }
  if (threads && (*threads < 1 || *threads > 4096)) {
    throw ConfigError(fmt::format("monte_carlo: threads = {}: must be in [1, 4096] (None: one per core)", *threads));
  }
  if (first < 0 || first > kMaxEnsembleFirst) {
    throw ConfigError(fmt::format("monte_carlo: first = {}: must be in [0, 2^53]", first));
  }
  const std::optional<TrajectoryOptions> saved = trajectory_options(trajectories);
  const std::string path = py::module_::import("os").attr("fspath")(scenario_path).cast<std::string>();
  EnsembleOptions options;
  options.first = first;
  options.runs = runs ? *runs : -1;
  options.threads = threads ? static_cast<int>(*threads) : 0;
  EnsembleResult result;
  std::exception_ptr error;
  bool interrupted = false;
  std::optional<TrajectoryPlan> plan;
  std::optional<TrajectorySet> set;
  {
    py::gil_scoped_release nogil;
    const Ensemble ensemble(path);  // a ConfigError propagates with the GIL taken back
    if (saved) {  // as `uavdyn mc --trajectories`: the plan and the size checked before any run
      plan.emplace(ensemble.make_trajectory_plan(*saved));
      const long n = resolve_run_count(ensemble, options);
      check_trajectory_bytes(*plan, first, n);
      set.emplace(*plan, first, n);
      options.trajectories = &*plan;
      options.on_run_done = [&set](const RunRecord& r, long, long) { set->add(r.run, r.trajectory); };
    }
    // The runs on a thread of their own; this thread takes the GIL every 20 ms to run Python's
    // signal handlers (PyErr_CheckSignals: Ctrl-C raises KeyboardInterrupt there), and a raised
    // exception sets the stop request, which the runs read between steps.
    std::atomic<bool> stop{false};
    std::atomic<bool> finished{false};
    std::thread runner([&] {
      try {
        result = run_ensemble(ensemble, options, &stop);
      } catch (...) {
        error = std::current_exception();
      }
      finished.store(true);
    });
    while (!finished.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      const py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) {  // the error (KeyboardInterrupt) is now set
        interrupted = true;
        stop.store(true);
        break;
      }
    }
    runner.join();
  }
  if (interrupted) {
    throw py::error_already_set();  // the handler's exception, after the runs stopped
  }
  if (error) {
    std::rethrow_exception(error);
  }
  py::dict out;
  out["runs"] = runs_dict(result);
  out["summary"] = to_dict(ensemble_summary(result));
  if (set) {
    out["trajectories"] = trajectories_dict(*set, result);
  }
  return out;
}

}  // namespace

void bind_ensemble(py::module_& m) {
  m.def("monte_carlo", &monte_carlo, py::arg("scenario_path"), py::arg("runs") = py::none(),
        py::arg("threads") = py::none(), py::arg("first") = 0, py::arg("trajectories") = py::none(),
        "Runs [first, first + runs) of the scenario file's monte_carlo section (uavdyn mc), with the GIL "
        "released, on `threads` threads (None: one per core). runs None: monte_carlo.runs. Run k is bit for bit "
        "the same whatever first, runs and threads, so slices run anywhere concatenate into one call's table. "
        "Returns a dict: runs (the columns of runs.csv: run int64, seed uint64, each drawn value by its path "
        "float64, reason and message lists of str, t_end_s (s) float64, steps int64, each metric float64; one "
        "entry per run in run order) and summary (summary.json as a dict: metrics' statistics, end_reasons, "
        "wall_s, runs_per_s, aircraft_steps_per_s, complete). ConfigError for runs < 1, threads < 1, "
        "first < 0, or a bad scenario, dispersion or metric (file:line: path: rule). Ctrl-C (SIGINT) stops the "
        "runs between two steps and raises KeyboardInterrupt (the partial results are not returned). "
        "trajectories: None (default), True (uavdyn mc --trajectories' defaults) or a dict of columns (list of "
        "log columns; time_s is always first), every_sample (int, --trajectory-every) and every_run (int, "
        "--trajectory-every-run): the result then has trajectories, a dict of what the HDF5 file of uavdyn mc "
        "--trajectories holds under the same names: trajectories float64 (R, S, C) NaN-padded, columns, run "
        "int64 (R,), samples int64 (R,), format, complete, first, runs_requested, every_sample, every_run, "
        "base_seed. ConfigError for a bad key, column or value, or more than 1 GiB of samples.");
}

}  // namespace uavdyn::python
