#pragma once
/// @file
/// An ensemble's saved trajectories as one HDF5 file (docs/scenario_format.md, "Monte Carlo:
/// saved trajectories"; h5py and NumPy read it directly):
///
///   /trajectories  float64 [R, S, C]: saved run r, sample s, column c; NaN past a run's last sample
///                  attribute columns: C strings (time_s first, then the chosen log columns)
///   /run           int64 [R]: the run index of each row (run order)
///   /samples       int64 [R]: the saved samples of each row
///   /              attributes: format ("uavdyn-trajectories 1"), complete (uint8 0/1), first,
///                  runs_requested, every_sample, every_run (int64), base_seed (uint64)
///
/// R is the number of saved runs that ended (all of them when complete), S the most samples of any
/// of them. The file is built in memory (HDF5's core driver) and written through OutputFile
/// (uavdyn/io/output_file.hpp): a temporary renamed into place when the ensemble completed, left
/// as `<path>.partial` when it was interrupted; never a partial file under the final name.
/// Without HDF5 at build time (UAVDYN_WITH_HDF5=OFF or libhdf5-dev missing) the constructor
/// throws.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "uavdyn/ensemble/ensemble.hpp"
#include "uavdyn/ensemble/trajectories.hpp"

namespace uavdyn {

class OutputFile;

/// Whether this build writes trajectory files (found HDF5).
bool trajectory_files_supported();

class TrajectoryFile {
 public:
  /// Opens `path` through OutputFile now (so that a directory, a missing folder or an input file
  /// fails before any run) for runs [first, first + runs). Throws std::runtime_error for a path
  /// OutputFile refuses or a build without HDF5, and ConfigError when plan.bytes(first, runs)
  /// exceeds kMaxTrajectoryBytes.
  TrajectoryFile(const std::string& path, const TrajectoryPlan& plan, long first, long runs,
                 const std::vector<std::string>& inputs = {});
  ~TrajectoryFile();
  TrajectoryFile(const TrajectoryFile&) = delete;
  TrajectoryFile& operator=(const TrajectoryFile&) = delete;

  /// Keeps a run's samples (a run the plan saves: RunRecord::trajectory). One call at a time
  /// (EnsembleOptions::on_run_done is called under a lock).
  void add(const RunRecord& run);

  /// Writes the file: committed under its name when `complete`, else left as `<path>.partial`.
  /// Returns the name written. Throws std::runtime_error when HDF5 or the write fails.
  std::string finish(bool complete, std::uint64_t base_seed);

 private:
  TrajectorySet set_;
  std::unique_ptr<OutputFile> out_;
};

}  // namespace uavdyn
