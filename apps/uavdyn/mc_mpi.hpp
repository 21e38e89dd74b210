#pragma once
// uavdyn mc across MPI ranks (docs/mpi.md): the runs [first, first + N) are split into R
// contiguous blocks, each rank flies its block with run_ensemble on its threads, and rank 0
// gathers every RunRecord (serialized to bytes) into one EnsembleResult equal to the one process
// result. Built only with UAVDYN_HAVE_MPI; the core library never sees MPI.
#include <atomic>
#include <csignal>
#include <functional>
#include <string>

#include "uavdyn/ensemble/ensemble.hpp"

namespace uavdyn::cli {

/// The number of processes the MPI launcher started, read from its environment before any MPI
/// call (OMPI_COMM_WORLD_SIZE of Open MPI's mpirun, PMI_SIZE of MPICH/Slurm PMI, SLURM_STEP_NUM_TASKS
/// with PMIX_RANK of `srun --mpi=pmix`); 1 when not under a launcher or when unreadable.
int mpi_launcher_size();

#ifdef UAVDYN_HAVE_MPI

/// MPI_Init_thread (MPI_THREAD_FUNNELED: only the calling thread makes MPI calls) and
/// MPI_Finalize. One per process.
class MpiWorld {
 public:
  MpiWorld();
  ~MpiWorld();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Ranks on this node (MPI_COMM_TYPE_SHARED): the default threads are the cores over these.
  int local_size() const { return local_size_; }

  /// Rank 0's `value`, on every rank.
  int broadcast(int value) const;
  /// The largest `value` of all ranks, on every rank.
  int max_of(int value) const;

 private:
  int rank_ = 0;
  int size_ = 1;
  int local_size_ = 1;
};

/// How the ranks' ensemble ended.
struct RanksOutcome {
  /// On rank 0: every run of every rank, in run order, each with its saved samples
  /// (RunRecord::trajectory) when whole.trajectories keeps it; elsewhere empty.
  EnsembleResult result;
  int signal = 0;         ///< the largest signal number a rank was stopped by (0: none)
  bool failed = false;    ///< a rank's run_ensemble threw (that rank printed the message)
};

/// Flies runs [whole.first, whole.first + runs) across the ranks of `world`: rank r takes the
/// block [first + runs r / R, first + runs (r + 1) / R) on whole.threads threads (0: the cores of
/// its node over the ranks there). Every 20 ms the ranks exchange (MPI_Allreduce) their stop
/// request, progress and state, so a stop on any rank stops all, and `progress(done, runs)` is
/// called on rank 0 with the runs done by all. `runs` must already be checked
/// (resolve_run_count) on every rank. result.threads is the sum of the ranks' threads; wall_s
/// runs from the start to the end of the gather on rank 0.
RanksOutcome run_ensemble_across_ranks(const MpiWorld& world, const Ensemble& ensemble,
                                       const EnsembleOptions& whole, long runs, std::atomic<bool>& stop_request,
                                       const volatile std::sig_atomic_t& local_signal,
                                       const std::function<void(long done, long total)>& progress);

#endif  // UAVDYN_HAVE_MPI

}  // namespace uavdyn::cli
