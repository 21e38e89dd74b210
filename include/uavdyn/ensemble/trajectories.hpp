#pragma once
/// @file
/// Which samples of which runs of an ensemble are saved as trajectories (`uavdyn mc
/// --trajectories`, docs/scenario_format.md "Monte Carlo: saved trajectories"): chosen log
/// columns, every k-th logged sample of every m-th run. The plan is resolved once against the
/// log's columns; a run's recorder fills a buffer reserved at its start (no allocation per step).

#include <cstddef>
#include <string>
#include <vector>

namespace uavdyn {

/// The most bytes of samples (saved runs x samples x columns x 8) a trajectory file may hold: 1 GiB.
/// The file is built in memory (a temporary renamed into place, like runs.csv), so this bounds
/// the memory too (about twice it at the end).
inline constexpr double kMaxTrajectoryBytes = 1073741824.0;

/// What to save (the CLI's --trajectory-columns, --trajectory-every, --trajectory-every-run).
struct TrajectoryOptions {
  /// Log columns (ScenarioFlight::log_column_names). `time_s` is always saved, first; the others
  /// follow in this order. Default: time_s, north_m, east_m, h_m, airspeed_mps.
  std::vector<std::string> columns = {"north_m", "east_m", "h_m", "airspeed_mps"};
  long every_sample = 1;  ///< keep logged samples 0, k, 2k, ... of a run (k >= 1)
  long every_run = 1;     ///< keep the runs whose index is a multiple of m (m >= 1): the same runs in any slice
};

/// TrajectoryOptions resolved against a log's columns and the nominal run length.
class TrajectoryPlan {
 public:
  /// Throws ConfigError "trajectories: column 'x' is not a log column (did you mean 'y'?)", for a
  /// column given twice, every_sample or every_run < 1 (or > 10^9), or max_log_rows < 1.
  /// `max_log_rows`: an upper bound of the logged samples of one run.
  TrajectoryPlan(const TrajectoryOptions& options, const std::vector<std::string>& log_columns, long max_log_rows);

  /// The saved columns (time_s first).
  const std::vector<std::string>& columns() const { return names_; }
  /// Their indices in a log row.
  const std::vector<long>& indices() const { return index_; }
  long every_sample() const { return every_sample_; }
  long every_run() const { return every_run_; }
  /// The most saved samples of one run: ceil(max_log_rows / every_sample).
  long max_samples() const { return max_samples_; }
  /// Whether run `run` is saved (run % every_run == 0).
  bool keeps(long run) const { return run % every_run_ == 0; }
  /// How many runs of [first, first + runs) are saved.
  long saved_runs(long first, long runs) const;
  /// The bytes of samples of those runs at max_samples(): saved_runs x max_samples x columns x 8.
  double bytes(long first, long runs) const;

 private:
  std::vector<std::string> names_;
  std::vector<long> index_;
  long every_sample_ = 1;
  long every_run_ = 1;
  long max_samples_ = 0;
};

/// Throws ConfigError when plan.bytes(first, runs) exceeds kMaxTrajectoryBytes (naming the saved
/// runs, samples and columns, and how to save fewer).
void check_trajectory_bytes(const TrajectoryPlan& plan, long first, long runs);

/// Records one run's saved samples: reserve() at the run's start (allocates), add() per logged
/// row (no allocation: it never grows past max_samples).
class TrajectoryRecorder {
 public:
  /// Reserves max_samples() x columns values in `out` (cleared) and starts counting samples.
  TrajectoryRecorder(const TrajectoryPlan& plan, std::vector<double>& out);
  /// One logged row: kept when its sample index is a multiple of every_sample.
  void add(const double* row);

 private:
  const TrajectoryPlan* plan_;
  std::vector<double>* out_;
  std::size_t capacity_;
  long seen_ = 0;
};

/// The saved samples of an ensemble's runs gathered in run order, whatever order they end in:
/// what TrajectoryFile writes and `uavdyn.monte_carlo(trajectories=...)` returns.
class TrajectorySet {
 public:
  /// For runs [first, first + runs) of `plan` (which must outlive it).
  TrajectorySet(const TrajectoryPlan& plan, long first, long runs);

  /// A run that ended, with its samples (row-major, samples x columns; RunRecord::trajectory).
  /// Ignored when the plan does not save the run or it is outside the range.
  void add(long run, const std::vector<double>& samples);

  /// The saved runs that ended as one block (the HDF5 file's datasets).
  struct Cube {
    std::size_t runs = 0;     ///< R: saved runs that ended
    std::size_t samples = 1;  ///< S: the most samples of any of them (at least 1)
    std::size_t columns = 0;  ///< C: plan.columns().size()
    std::vector<double> values;         ///< [R, S, C] row-major, NaN past a run's last sample
    std::vector<long> run;              ///< [R] run index of each row, ascending
    std::vector<long> samples_per_run;  ///< [R] samples of each row
  };
  /// The cube of the runs added so far (moves their samples out: call once).
  Cube take_cube();

  const TrajectoryPlan& plan() const { return *plan_; }
  long first() const { return first_; }
  long runs() const { return runs_; }

 private:
  const TrajectoryPlan* plan_;
  long first_, runs_, first_saved_;
  std::vector<std::vector<double>> rows_;  // per saved run, in run order
  std::vector<char> ended_;
};

}  // namespace uavdyn
