// uavdyn mc SCENARIO.yaml -o OUT_DIR: flies the scenario's Monte Carlo ensemble and writes
// OUT_DIR/runs.csv and OUT_DIR/summary.json.
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <system_error>

#include "commands.hpp"
#include "stop_signals.hpp"
#include "mc_mpi.hpp"
#include "record_json.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/core/limits.hpp"
#include "uavdyn/ensemble/ensemble.hpp"
#include "uavdyn/ensemble/ensemble_report.hpp"
#include "uavdyn/ensemble/trajectory_file.hpp"
#include "uavdyn/io/output_file.hpp"
#include "uavdyn/io/scenario_overrides.hpp"

namespace uavdyn::cli {

namespace {

struct McOptions {
  std::string scenario;
  std::string out_dir;
  long runs = -1;
  int threads = 0;
  long first = 0;
  bool quiet = false;
  std::string trajectories;                 // --trajectories FILE.h5 ("" none)
  std::vector<std::string> trajectory_columns;  // --trajectory-columns (empty: the default)
  long trajectory_every = 1;                // --trajectory-every
  long trajectory_every_run = 1;            // --trajectory-every-run
  std::vector<std::string> set;             // --set key.path=value, in order
  std::vector<ScenarioOverride> overrides;  // parsed from `set` before the ensemble is made
};

/// Writes `path` through OutputFile: committed when `complete`, else left as <path>.partial.
/// Returns the name written.
template <class Write>
std::string write_output(const std::string& path, const std::vector<std::string>& inputs, bool complete,
                         Write&& write) {
  OutputFile out(path, inputs);
  write(out.stream());
  if (complete) {
    out.commit();
    return path;
  }
  return out.keep_partial();
}

/// The progress line on a terminal: runs done, runs/s, ETA (at most every 200 ms).
class Progress {
 public:
  explicit Progress(bool show) : show_(show), wall0_(std::chrono::steady_clock::now()), last_(wall0_) {}
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress() { finish(); }
  /// Ends the progress line (before the closing messages).
  void finish() {
    if (shown_) {
      std::fputs("\n", stderr);
      shown_ = false;
    }
  }
  bool showing() const { return show_; }
  void update(long done, long total) {
    const auto now = std::chrono::steady_clock::now();
    if (!show_ || (done < total && now - last_ < std::chrono::milliseconds(200))) {
      return;
    }
    last_ = now;
    const double wall = std::chrono::duration<double>(now - wall0_).count();
    const double rate = wall > 0 ? static_cast<double>(done) / wall : 0.0;
    std::fprintf(stderr, "\rmc: %ld of %ld runs, %.3g runs/s, ETA %.0f s   ", done, total, rate,
                 rate > 0 ? static_cast<double>(total - done) / rate : 0.0);
    std::fflush(stderr);
    shown_ = true;
  }

 private:
  bool show_;
  std::chrono::steady_clock::time_point wall0_;
  std::chrono::steady_clock::time_point last_;
  bool shown_ = false;
};

/// 2 with the message when OUT_DIR exists and is not a folder, else 0.
int check_out_dir(const McOptions& opt) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(opt.out_dir, ec) && !fs::is_directory(opt.out_dir, ec)) {
    std::fprintf(stderr, "error: -o %s: exists and is not a directory (OUT_DIR is a folder for runs.csv and "
                         "summary.json)\n", opt.out_dir.c_str());
    return 2;
  }
  return 0;
}

/// 1 with the message when OUT_DIR is missing and cannot be made, else 0.
int make_out_dir(const McOptions& opt) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(opt.out_dir, ec) && !fs::create_directory(opt.out_dir, ec)) {
    std::fprintf(stderr, "error: -o %s: cannot create the folder: %s\n", opt.out_dir.c_str(), ec.message().c_str());
    return 1;
  }
  return 0;
}

/// 2 with the message when --trajectories names runs.csv or summary.json of OUT_DIR, else 0.
int check_trajectory_path(const McOptions& opt) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path t = fs::weakly_canonical(opt.trajectories, ec);
  for (const char* name : {"runs.csv", "summary.json"}) {
    if (!ec && t == fs::weakly_canonical(fs::path(opt.out_dir) / name, ec)) {
      std::fprintf(stderr, "error: --trajectories %s: is OUT_DIR's %s\n", opt.trajectories.c_str(), name);
      return 2;
    }
  }
  return 0;
}

/// The plan of --trajectories into `plan` (left empty without the option); 2 with the message
/// ("trajectories: column ...") when a column or option is bad, else 0.
int make_trajectory_plan(const McOptions& opt, const Ensemble& ensemble, std::optional<TrajectoryPlan>& plan,
                         bool print) {
  if (opt.trajectories.empty()) {
    return 0;
  }
  TrajectoryOptions t;
  if (!opt.trajectory_columns.empty()) {
    t.columns = opt.trajectory_columns;
  }
  t.every_sample = opt.trajectory_every;
  t.every_run = opt.trajectory_every_run;
  try {
    plan.emplace(ensemble.make_trajectory_plan(t));
  } catch (const ConfigError& e) {
    if (print) {
      std::fprintf(stderr, "error: %s\n", e.what());
    }
    return 2;
  }
  return 0;
}

/// Writes the trajectory file of `result`; 1 with the message when that fails (a full disk),
/// which still leaves runs.csv and summary.json to be written.
int finish_trajectories(TrajectoryFile& trajectories, const EnsembleResult& result) {
  try {
    const std::string name = trajectories.finish(result.complete, result.base_seed);
    if (!result.complete) {
      std::fprintf(stderr, "error: the trajectories so far are in %s (marked incomplete)\n", name.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}

/// Writes runs.csv and summary.json of `result` and returns the exit status (128 + the signal
/// when the ensemble was stopped). `ranks` > 1 names the MPI ranks in the closing line.
int write_results(const McOptions& opt, const Ensemble& ensemble, const EnsembleResult& result, int signo,
                  int ranks) {
  namespace fs = std::filesystem;
  const std::vector<std::string>& inputs = ensemble.scenario().nominal().input_files;
  const fs::path dir(opt.out_dir);
  const std::string runs_file = write_output((dir / "runs.csv").string(), inputs, result.complete,
                                             [&](std::FILE* f) { write_runs_csv(result, f); });
  Record summary = ensemble_summary(result);
  summary.add("runs_file", fs::path(runs_file).filename().string());
  const std::string summary_file =
      write_output((dir / "summary.json").string(), inputs, result.complete,
                   [&](std::FILE* f) { std::fprintf(f, "%s\n", to_json(summary).dump(2).c_str()); });
  if (!result.complete) {
    const std::string by = signo == SIGINT ? "SIGINT" : signo == SIGTERM ? "SIGTERM" : "a signal";
    std::fprintf(stderr, "error: the ensemble was interrupted by %s: %zu of %ld runs ended; the results so far "
                         "are in %s and %s (marked incomplete)\n",
                 by.c_str(), result.runs.size(), result.requested, runs_file.c_str(), summary_file.c_str());
    return 128 + (signo > 0 ? signo : SIGINT);
  }
  if (!opt.quiet) {
    long good = 0;
    for (const RunRecord& r : result.runs) {
      good += r.reason == "completed" || r.reason == "ground" ? 1 : 0;
    }
    const std::string where = ranks > 1 ? fmt::format("{} threads on {} MPI ranks", result.threads, ranks)
                                        : fmt::format("{} threads", result.threads);
    std::printf("%zu runs (%ld completed or reached the ground, %ld failed) on %s in %.3f s: %.3g runs/s, "
                "%.3g aircraft-steps/s; %s, %s\n",
                result.runs.size(), good, static_cast<long>(result.runs.size()) - good, where.c_str(), result.wall_s,
                static_cast<double>(result.runs.size()) / result.wall_s,
                static_cast<double>(result.steps) / result.wall_s, runs_file.c_str(), summary_file.c_str());
  }
  return 0;
}

#ifdef UAVDYN_HAVE_MPI
/// The mc command under an MPI launcher with several processes (docs/mpi.md). Every step that
/// can fail is agreed on by all ranks before the next, so a bad scenario ends every rank with
/// the same status and rank 0 alone prints the usual message; only rank 0 writes.
int run_mc_ranks(const McOptions& opt) {
  const MpiWorld world;
  // The handlers go in before the first collective: once rank 0 has made the output folder
  // (after the max_of below, which every rank reaches), a SIGINT or SIGTERM on any rank is a stop
  // request, never the default action that would make the launcher kill rank 0 before it writes.
  const StopSignals signals;
  const bool root = world.rank() == 0;
  if (const int code = world.broadcast(root ? check_out_dir(opt) : 0); code != 0) {
    return code;
  }
  if (!opt.trajectories.empty()) {
    if (const int code = world.broadcast(root ? check_trajectory_path(opt) : 0); code != 0) {
      return code;
    }
  }
  EnsembleOptions whole;
  whole.first = opt.first;
  whole.runs = opt.runs;
  whole.threads = opt.threads;
  std::unique_ptr<Ensemble> ensemble;
  long runs = 0;
  std::exception_ptr error;
  try {
    ensemble = std::make_unique<Ensemble>(opt.scenario, opt.overrides);
    runs = resolve_run_count(*ensemble, whole);
  } catch (...) {
    error = std::current_exception();
  }
  const int root_failed = world.broadcast(error ? 1 : 0);
  if (world.max_of(error ? 1 : 0) != 0) {
    if (root && error) {
      std::rethrow_exception(error);  // main() prints it as in one process; exit 1
    }
    if (error && root_failed == 0) {  // e.g. the file is not readable on this rank's node
      try {
        std::rethrow_exception(error);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "error: mc: rank %d: %s\n", world.rank(), e.what());
      }
    }
    return 1;
  }
  // Saved trajectories: every rank flies with the plan (the same on every rank: the same scenario
  // and options), the ranks' samples travel with their runs, and rank 0 alone writes the file,
  // from the same runs in the same order as one process: the same file byte for byte.
  std::optional<TrajectoryPlan> plan;
  if (const int code = world.max_of(make_trajectory_plan(opt, *ensemble, plan, root)); code != 0) {
    return code;
  }
  whole.trajectories = plan ? &*plan : nullptr;
  std::error_code ec;
  const bool made_out_dir = root && !std::filesystem::exists(opt.out_dir, ec);
  if (const int code = world.broadcast(root ? make_out_dir(opt) : 0); code != 0) {
    return code;
  }
  std::unique_ptr<TrajectoryFile> trajectories;
  if (plan) {
    std::exception_ptr file_error;
    if (root) {
      try {  // as in one process: after OUT_DIR is made, before any run
        trajectories = std::make_unique<TrajectoryFile>(opt.trajectories, *plan, opt.first, runs,
                                                        ensemble->scenario().nominal().input_files);
      } catch (...) {
        file_error = std::current_exception();
        if (made_out_dir) {
          std::filesystem::remove(opt.out_dir, ec);  // only when still empty
        }
      }
    }
    if (world.broadcast(file_error ? 1 : 0) != 0) {
      if (root) {
        std::rethrow_exception(file_error);  // main() prints it as in one process; exit 1
      }
      return 1;
    }
  }
  Progress progress(root && !opt.quiet && isatty(STDERR_FILENO));
  const RanksOutcome outcome = run_ensemble_across_ranks(
      world, *ensemble, whole, runs, g_stop_request, g_signal,
      [&](long done, long total) { progress.update(done, total); });
  progress.finish();
  if (outcome.failed) {
    return 1;
  }
  if (!root) {
    const bool stopped = g_stop_request.load() || outcome.signal != 0;
    return stopped ? 128 + (outcome.signal > 0 ? outcome.signal : SIGINT) : 0;
  }
  int trajectory_status = 0;
  if (trajectories) {
    for (const RunRecord& r : outcome.result.runs) {
      trajectories->add(r);
    }
    trajectory_status = finish_trajectories(*trajectories, outcome.result);
  }
  const int status = write_results(opt, *ensemble, outcome.result, outcome.signal, world.size());
  return status != 0 ? status : trajectory_status;
}
#endif

int run_mc(McOptions& opt) {
  try {
    for (const std::string& text : opt.set) {
      opt.overrides.push_back(parse_scenario_override(text));
    }
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;  // a malformed option is a usage error
  }
#ifdef UAVDYN_HAVE_MPI
  // MPI_Init only under a launcher that started several processes: a plain `uavdyn mc` (and
  // every other command) never touches MPI.
  if (mpi_launcher_size() > 1) {
    return run_mc_ranks(opt);
  }
#endif
  if (const int code = check_out_dir(opt); code != 0) {
    return code;
  }
  const StopSignals signals;
  const Ensemble ensemble(opt.scenario, opt.overrides);
  EnsembleOptions options;
  options.first = opt.first;
  options.runs = opt.runs;
  options.threads = opt.threads;
  std::optional<TrajectoryPlan> plan;
  std::unique_ptr<TrajectoryFile> trajectories;
  if (!opt.trajectories.empty()) {
    if (const int code = check_trajectory_path(opt); code != 0) {
      return code;
    }
    if (const int code = make_trajectory_plan(opt, ensemble, plan, true); code != 0) {
      return code;
    }
    options.trajectories = &*plan;
  }
  std::error_code ec;
  const bool made_out_dir = !std::filesystem::exists(opt.out_dir, ec);
  if (const int code = make_out_dir(opt); code != 0) {
    return code;
  }
  if (plan) {
    // After OUT_DIR is made (the file may be in it), before any run; a refused file (a folder, an
    // input, too large) leaves no empty OUT_DIR behind.
    try {
      trajectories = std::make_unique<TrajectoryFile>(opt.trajectories, *plan, opt.first,
                                                      resolve_run_count(ensemble, options),
                                                      ensemble.scenario().nominal().input_files);
    } catch (...) {
      if (made_out_dir) {
        std::filesystem::remove(opt.out_dir, ec);  // only when still empty
      }
      throw;
    }
  }
  Progress progress(!opt.quiet && isatty(STDERR_FILENO));
  if (progress.showing() || trajectories) {
    options.on_run_done = [&](const RunRecord& r, long done, long total) {
      if (trajectories) {
        trajectories->add(r);
      }
      progress.update(done, total);
    };
  }
  const EnsembleResult result = run_ensemble(ensemble, options, &g_stop_request);
  progress.finish();
  const int trajectory_status = trajectories ? finish_trajectories(*trajectories, result) : 0;
  const int status = write_results(opt, ensemble, result, g_signal, 1);
  return status != 0 ? status : trajectory_status;
}

}  // namespace

void register_mc_command(CLI::App& app) {
  auto opt = std::make_shared<McOptions>();
  CLI::App* sub = app.add_subcommand(
      "mc",
      "Fly a scenario's Monte Carlo ensemble (its monte_carlo section; docs/scenario_format.md, \"Monte Carlo "
      "ensembles\") and write OUT_DIR/runs.csv (one row per run: run, seed, the drawn values, reason, message, "
      "t_end_s, the metrics) and OUT_DIR/summary.json (per metric count, mean, std, min, max, p1 ... p99; the "
      "runs by end reason; wall time, runs/s, aircraft-steps/s; complete). A failed run is a row, never the end "
      "of the others. SIGINT or SIGTERM stops cleanly: the results so far are left as runs.csv.partial and "
      "summary.json.partial with complete: false. --trajectories FILE.h5 also saves chosen log columns of the runs "
      "(HDF5). Exit status 0 when every run ended by itself. Built with MPI, "
      "`mpirun -n R uavdyn mc ...` splits the runs across R ranks (each with --threads threads) and rank 0 writes "
      "the same files as one process (docs/mpi.md).");
  sub->add_option("scenario", opt->scenario, "scenario file (YAML) with a monte_carlo section")
      ->required()
      ->check(input_file_check());
  sub->add_option("-o,--output", opt->out_dir, "folder for runs.csv and summary.json (made if missing)")->required();
  sub->add_option("--runs", opt->runs, "number of runs (default: monte_carlo.runs), at most 10^6 per invocation")
      ->check(CLI::Range(1L, kMaxEnsembleRuns));
  sub->add_option("--threads", opt->threads, "worker threads (default: one per core)")->check(CLI::PositiveNumber);
  sub->add_option("--first", opt->first, "index of the first run (default 0): run k is the same in any slice")
      ->check(CLI::Range(0L, kMaxEnsembleFirst));
  sub->add_flag("-q,--quiet", opt->quiet, "print nothing but errors (no progress line)");
  sub->add_option("--trajectories", opt->trajectories,
                  "also write the runs' time histories to this HDF5 file (datasets /trajectories [runs, samples, "
                  "columns], /run, /samples; docs/scenario_format.md, \"Monte Carlo: saved trajectories\"); left as "
                  "FILE.partial when interrupted");
  sub->add_option("--trajectory-columns", opt->trajectory_columns,
                  "log columns to save, comma-separated (time_s is always first; default north_m,east_m,h_m,"
                  "airspeed_mps)")
      ->delimiter(',');
  sub->add_option("--trajectory-every", opt->trajectory_every, "save every k-th logged sample (default 1)")
      ->check(CLI::Range(1L, 1000000000L));
  sub->add_option("--trajectory-every-run", opt->trajectory_every_run,
                  "save the runs whose index is a multiple of m (default 1: every run)")
      ->check(CLI::Range(1L, 1000000000L));
  sub->add_option("--set", opt->set,
                  "KEY.PATH=VALUE: override a key of the scenario in every run (repeatable, applied in order), as "
                  "`uavdyn sim --set` does, e.g. --set wind.steady_ned_mps=[0,5,0], --set vehicle.mass_kg=15; "
                  "checked by the file's rules. A dispersed key (or one above or below it), monte_carlo.* and "
                  "simulation.seed cannot be overridden")
      ->allow_extra_args(false);
  set_action(sub, [opt] { return run_mc(*opt); });
}

}  // namespace uavdyn::cli
