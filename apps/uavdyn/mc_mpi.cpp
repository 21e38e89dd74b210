// uavdyn mc across MPI ranks: the split, the stop/progress exchange and the gather of the runs.
#include "mc_mpi.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <string>

#ifdef UAVDYN_HAVE_MPI
#include <mpi.h>

#include "mpi_library.hpp"  // after <mpi.h>: MPI loaded on first use

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <limits>
#include <map>
#include <stdexcept>
#include <thread>
#include <vector>
#endif

namespace uavdyn::cli {

namespace {

/// A positive integer from the environment variable `name`, or 0.
long env_count(const char* name) {
  const char* s = std::getenv(name);
  if (s == nullptr || *s == '\0') {
    return 0;
  }
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s, &end, 10);
  return errno == 0 && *end == '\0' && v > 0 ? v : 0;
}

}  // namespace

int mpi_launcher_size() {
  long n = env_count("OMPI_COMM_WORLD_SIZE");
  if (n == 0) {
    n = env_count("PMI_SIZE");
  }
  if (n == 0 && std::getenv("PMIX_RANK") != nullptr) {
    n = env_count("SLURM_STEP_NUM_TASKS");
  }
  return static_cast<int>(std::clamp<long>(n, 1, 1 << 24));
}

#ifdef UAVDYN_HAVE_MPI

MpiWorld::MpiWorld() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  // MPI's default error handler stays (MPI_ERRORS_ARE_FATAL): a failed call ends the whole job
  // with MPI's message, never one rank waiting for the others.
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm node{};
  if (MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node) == MPI_SUCCESS) {
    MPI_Comm_size(node, &local_size_);
    MPI_Comm_free(&node);
  }
}

MpiWorld::~MpiWorld() { MPI_Finalize(); }

int MpiWorld::broadcast(int value) const {
  MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return value;
}

int MpiWorld::max_of(int value) const {
  int out = value;
  MPI_Allreduce(&value, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

namespace {

// A RunRecord as bytes: run, seed, values (count, doubles), reason, message (length, bytes),
// t_end, steps, metrics (count, doubles), trajectory (count, doubles; 0 when not saved). Same machine representation on
// every rank (one build on a homogeneous cluster); the doubles travel bit for bit.
template <class T>
void put(std::string& b, const T& x) {
  b.append(reinterpret_cast<const char*>(&x), sizeof x);
}

void put_doubles(std::string& b, const std::vector<double>& v) {
  put(b, static_cast<std::uint64_t>(v.size()));
  b.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
}

void put_string(std::string& b, const std::string& s) {
  put(b, static_cast<std::uint64_t>(s.size()));
  b.append(s);
}

class Reader {
 public:
  Reader(const char* p, const char* end) : p_(p), end_(end) {}
  bool done() const { return p_ == end_; }

  template <class T>
  T get() {
    T x{};
    take(&x, sizeof x);
    return x;
  }
  std::vector<double> doubles() {
    std::vector<double> v(count(sizeof(double)));
    take(v.data(), v.size() * sizeof(double));
    return v;
  }
  std::string string() {
    std::string s(count(1), '\0');
    take(s.data(), s.size());
    return s;
  }

 private:
  std::size_t count(std::size_t unit) {
    const auto n = get<std::uint64_t>();
    if (n > static_cast<std::uint64_t>(end_ - p_) / unit) {
      throw std::runtime_error("mc: a rank's runs arrived truncated");
    }
    return static_cast<std::size_t>(n);
  }
  void take(void* out, std::size_t n) {
    if (n > static_cast<std::size_t>(end_ - p_)) {
      throw std::runtime_error("mc: a rank's runs arrived truncated");
    }
    if (n == 0) {
      return;  // an empty vector's data() may be null, and memcpy's arguments must not be
    }
    std::memcpy(out, p_, n);
    p_ += n;
  }
  const char* p_;
  const char* end_;
};

std::string pack(const std::vector<RunRecord>& runs) {
  std::string b;
  for (const RunRecord& r : runs) {
    put(b, static_cast<std::int64_t>(r.run));
    put(b, r.seed);
    put_doubles(b, r.values);
    put_string(b, r.reason);
    put_string(b, r.message);
    put(b, r.t_end);
    put(b, static_cast<std::int64_t>(r.steps));
    put_doubles(b, r.metrics);
    put_doubles(b, r.trajectory);
  }
  return b;
}

void unpack(const char* p, const char* end, std::vector<RunRecord>& out) {
  Reader in(p, end);
  while (!in.done()) {
    RunRecord r;
    r.run = static_cast<long>(in.get<std::int64_t>());
    r.seed = in.get<std::uint64_t>();
    r.values = in.doubles();
    r.reason = in.string();
    r.message = in.string();
    r.t_end = in.get<double>();
    r.steps = static_cast<long>(in.get<std::int64_t>());
    r.metrics = in.doubles();
    r.trajectory = in.doubles();
    out.push_back(std::move(r));
  }
}

/// Gathers every rank's packed runs on rank 0 (MPI_Gather of the sizes, MPI_Gatherv of the bytes).
std::vector<RunRecord> gather_runs(const MpiWorld& world, const std::vector<RunRecord>& mine) {
  const std::string bytes = pack(mine);
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw std::runtime_error("mc: a rank's runs exceed 2 GiB; use more ranks");
  }
  const int n = static_cast<int>(bytes.size());
  const bool root = world.rank() == 0;
  std::vector<int> sizes(root ? static_cast<std::size_t>(world.size()) : 0);
  MPI_Gather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> offsets(sizes.size(), 0);
  long long total = 0;
  for (std::size_t r = 0; r < sizes.size(); ++r) {
    offsets[r] = static_cast<int>(total);
    total += sizes[r];
  }
  if (total > std::numeric_limits<int>::max()) {
    throw std::runtime_error("mc: the runs exceed 2 GiB on rank 0; run fewer per call (--first, --runs)");
  }
  std::vector<char> all(static_cast<std::size_t>(total));
  MPI_Gatherv(bytes.data(), n, MPI_BYTE, all.data(), sizes.data(), offsets.data(), MPI_BYTE, 0, MPI_COMM_WORLD);
  std::vector<RunRecord> runs;
  if (root) {
    unpack(all.data(), all.data() + all.size(), runs);
    std::stable_sort(runs.begin(), runs.end(), [](const RunRecord& a, const RunRecord& b) { return a.run < b.run; });
  }
  return runs;
}

}  // namespace

RanksOutcome run_ensemble_across_ranks(const MpiWorld& world, const Ensemble& ensemble, const EnsembleOptions& whole,
                                       long runs, std::atomic<bool>& stop_request,
                                       const volatile std::sig_atomic_t& local_signal,
                                       const std::function<void(long done, long total)>& progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  const long long R = world.size();
  const long long r = world.rank();
  const long begin = whole.first + static_cast<long>(runs * r / R);
  const long end = whole.first + static_cast<long>(runs * (r + 1) / R);

  EnsembleOptions mine;
  mine.first = begin;
  mine.runs = end - begin;
  mine.threads = whole.threads;
  mine.trajectories = whole.trajectories;
  if (mine.threads == 0) {
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    mine.threads = std::max(1, cores / std::max(1, world.local_size()));
  }
  std::atomic<long> done_here{0};
  // run_ensemble releases a run's saved samples after on_run_done (called under its lock): kept
  // here by run index, put back into the records before they travel to rank 0.
  std::map<long, std::vector<double>> saved;
  mine.on_run_done = [&](const RunRecord& run, long done, long) {
    if (!run.trajectory.empty()) {
      saved[run.run] = run.trajectory;
    }
    done_here.store(done, std::memory_order_relaxed);
  };

  EnsembleResult local;
  local.complete = true;
  std::exception_ptr error;
  std::atomic<bool> finished{false};
  // Only this (the main) thread calls MPI (MPI_THREAD_FUNNELED); the worker flies the block.
  std::thread worker([&] {
    try {
      if (mine.runs > 0) {
        local = run_ensemble(ensemble, mine, &stop_request);
      } else {
        local.complete = !stop_request.load();
        local.threads = 0;
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: mc: rank %d: %s\n", world.rank(), e.what());
      error = std::current_exception();
    } catch (...) {
      error = std::current_exception();
    }
    finished.store(true, std::memory_order_release);
  });
  long sums[4] = {0, 1, 0, 0};  // ranks stopped, ranks still flying, runs done, ranks failed
  while (sums[1] > 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const bool fin = finished.load(std::memory_order_acquire);
    long mine_now[4] = {stop_request.load() ? 1 : 0, fin ? 0 : 1, done_here.load(), fin && error ? 1 : 0};
    MPI_Allreduce(mine_now, sums, 4, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
    if (sums[0] > 0 || sums[3] > 0) {
      stop_request.store(true);
    }
    if (progress && world.rank() == 0) {
      progress(sums[2], runs);
    }
  }
  worker.join();

  RanksOutcome out;
  out.signal = world.max_of(static_cast<int>(local_signal));
  out.failed = sums[3] > 0;
  if (out.failed) {
    return out;
  }
  // threads and steps summed, complete the least of all ranks.
  long counts[3] = {static_cast<long>(local.threads), local.steps, local.complete ? 1 : 0};
  long totals[3] = {0, 0, 0};
  MPI_Reduce(counts, totals, 2, MPI_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
  MPI_Reduce(&counts[2], &totals[2], 1, MPI_LONG, MPI_MIN, 0, MPI_COMM_WORLD);
  for (RunRecord& run : local.runs) {
    if (const auto it = saved.find(run.run); it != saved.end()) {
      run.trajectory = std::move(it->second);
    }
  }
  std::vector<RunRecord> all = gather_runs(world, local.runs);
  if (world.rank() != 0) {
    return out;
  }
  EnsembleResult& res = out.result;
  res.value_names = ensemble.dispersions().names();
  res.metric_names = ensemble.metrics().names();
  res.runs = std::move(all);
  res.first = whole.first;
  res.requested = runs;
  res.threads = static_cast<int>(totals[0]);
  res.base_seed = ensemble.scenario().monte_carlo().seed;
  res.complete = totals[2] == 1 && static_cast<long>(res.runs.size()) == runs;
  res.steps = totals[1];
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}

#endif  // UAVDYN_HAVE_MPI

}  // namespace uavdyn::cli
