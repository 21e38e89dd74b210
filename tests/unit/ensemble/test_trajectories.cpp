// Saved trajectories: the plan's checks and arithmetic, the recorder's no-allocation rule, a
// run's saved samples against the log rows of a single flight of the same seed (bit for bit), and
// the file's refusals before any run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "allocation_counter.hpp"
#include "config_error.hpp"
#include "ensemble_fixtures.hpp"
#include "temp_files.hpp"
#include "uavdyn/ensemble/ensemble.hpp"
#include "uavdyn/ensemble/run_seed.hpp"
#include "uavdyn/ensemble/trajectory_file.hpp"

namespace uavdyn {
namespace {

const std::vector<std::string> kColumns = {"time_s", "h_m", "north_m", "airspeed_mps"};

TrajectoryOptions columns(std::vector<std::string> c, long every_sample = 1, long every_run = 1) {
  TrajectoryOptions o;
  o.columns = std::move(c);
  o.every_sample = every_sample;
  o.every_run = every_run;
  return o;
}

TEST(TrajectoryPlan, ResolvesColumnsTimeFirst) {
  const TrajectoryPlan p(columns({"north_m", "h_m", "time_s"}, 3), kColumns, 10);
  EXPECT_EQ(p.columns(), (std::vector<std::string>{"time_s", "north_m", "h_m"}));
  EXPECT_EQ(p.indices(), (std::vector<long>{0, 2, 1}));
  EXPECT_EQ(p.max_samples(), 4);  // samples 0, 3, 6, 9 of 10
}

TEST(TrajectoryPlan, BadOptionsAreErrors) {
  EXPECT_EQ(test::config_error_of([] { TrajectoryPlan(columns({"nort_m"}), kColumns, 10); }),
            "trajectories: column 'nort_m' is not a log column (did you mean 'north_m'?)");
  EXPECT_EQ(test::config_error_of([] { TrajectoryPlan(columns({"h_m", "h_m"}), kColumns, 10); }),
            "trajectories: column 'h_m' is given twice");
  EXPECT_EQ(test::config_error_of([] { TrajectoryPlan(columns({"h_m"}, 0), kColumns, 10); }),
            "trajectories: every_sample = 0: must be in [1, 10^9]");
  EXPECT_EQ(test::config_error_of([] { TrajectoryPlan(columns({"h_m"}, 1, -2), kColumns, 10); }),
            "trajectories: every_run = -2: must be in [1, 10^9]");
}

TEST(TrajectoryPlan, SavedRunsCountsTheMultiplesInTheRange) {
  // Against a count by hand over every small range.
  for (long m = 1; m <= 5; ++m) {
    const TrajectoryPlan p(columns({}, 1, m), kColumns, 10);
    for (long first = 0; first < 12; ++first) {
      for (long runs = 1; runs < 12; ++runs) {
        long n = 0;
        for (long k = first; k < first + runs; ++k) n += k % m == 0 ? 1 : 0;
        EXPECT_EQ(p.saved_runs(first, runs), n) << m << " " << first << " " << runs;
      }
    }
  }
  const TrajectoryPlan p(columns({"h_m"}, 1, 4), kColumns, 10);
  EXPECT_EQ(p.bytes(0, 10), 3.0 * 10 * 2 * 8);  // runs 0, 4, 8 x 10 samples x 2 columns x 8 bytes
}

TEST(TrajectorySet, GathersTheSavedRunsInRunOrderNaNPadded) {
  // Runs [3, 10) with every 3rd run saved: 3, 6, 9. They end out of order, run 5 is not saved, run
  // 12 is outside the range; run 9 never ends (an interrupted ensemble), so it has no row.
  const TrajectoryPlan p(columns({"h_m"}, 1, 3), kColumns, 10);  // columns time_s, h_m
  TrajectorySet set(p, 3, 7);
  set.add(6, {0.0, 100.0, 0.5, 90.0, 1.0, 80.0});  // 3 samples
  set.add(5, {9.0, 9.0});
  set.add(12, {9.0, 9.0});
  set.add(3, {0.0, 50.0});  // 1 sample
  const TrajectorySet::Cube c = set.take_cube();
  EXPECT_EQ(c.runs, 2u);
  EXPECT_EQ(c.samples, 3u);
  EXPECT_EQ(c.columns, 2u);
  EXPECT_EQ(c.run, (std::vector<long>{3, 6}));
  EXPECT_EQ(c.samples_per_run, (std::vector<long>{1, 3}));
  ASSERT_EQ(c.values.size(), 12u);
  EXPECT_EQ(c.values[0], 0.0);  // run 3: its one sample, then NaN
  EXPECT_EQ(c.values[1], 50.0);
  for (std::size_t i = 2; i < 6; ++i) {
    EXPECT_TRUE(std::isnan(c.values[i])) << i;
  }
  EXPECT_EQ(std::vector<double>(c.values.begin() + 6, c.values.end()),
            (std::vector<double>{0.0, 100.0, 0.5, 90.0, 1.0, 80.0}));
}

TEST(TrajectorySet, NoRunEndedGivesAnEmptyCube) {
  const TrajectoryPlan p(columns({"h_m"}), kColumns, 10);
  TrajectorySet set(p, 0, 4);
  const TrajectorySet::Cube c = set.take_cube();
  EXPECT_EQ(c.runs, 0u);
  EXPECT_EQ(c.samples, 1u);  // an HDF5 dataset [0, 1, C], as the file always wrote
  EXPECT_TRUE(c.values.empty() && c.run.empty());
}

TEST(TrajectoryRecorder, KeepsEveryKthRowWithoutAllocating) {
  const TrajectoryPlan p(columns({"h_m"}, 2), kColumns, 5);
  std::vector<double> out;
  TrajectoryRecorder rec(p, out);
  const double rows[5][4] = {{0, 10, 0, 0}, {1, 11, 0, 0}, {2, 12, 0, 0}, {3, 13, 0, 0}, {4, 14, 0, 0}};
  test::start_counting_allocations();
  for (const auto& row : rows) rec.add(row);
  rec.add(rows[0]);  // a sixth row (beyond the bound of 5) is not kept: the buffer never grows
  rec.add(rows[0]);
  EXPECT_EQ(test::stop_counting_allocations(), 0);
  EXPECT_EQ(out, (std::vector<double>{0, 10, 2, 12, 4, 14}));
}

const char* kMc = R"(turbulence:
  model: dryden
  direct: {L_u_m: 200, L_v_m: 200, L_w_m: 50, sigma_u_mps: 1.06, sigma_v_mps: 1.06, sigma_w_mps: 0.7}
  wingspan_m: 10
monte_carlo:
  runs: 6
  seed: 3
  dispersions:
    - {path: initial.position.down_m, distribution: uniform, low: -30, high: -10}
)";

TEST(Trajectories, ARunsSamplesAreTheLogRowsOfASingleFlight) {
  // Run 4 of the ensemble (a dispersed height, turbulence) against the same draws flown alone
  // with the run's seed: every saved value equal bit for bit to the log row's.
  const test::TempFiles files;
  const Ensemble ensemble(files.write("drop.yaml", test::drop_scenario(kMc, 3.0, 0.01)));
  const TrajectoryPlan plan =
      ensemble.make_trajectory_plan(columns({"h_m", "gust_u_mps", "gust_w_mps", "v_down_mps"}, 2, 2));
  EnsembleOptions o;
  o.threads = 2;
  o.trajectories = &plan;
  std::vector<std::vector<double>> saved(6);
  o.on_run_done = [&](const RunRecord& r, long, long) { saved[static_cast<std::size_t>(r.run)] = r.trajectory; };
  const EnsembleResult result = run_ensemble(ensemble, o);
  ASSERT_TRUE(result.complete);
  for (const RunRecord& r : result.runs) EXPECT_TRUE(r.trajectory.empty());  // released after on_run_done
  EXPECT_TRUE(saved[1].empty() && saved[3].empty() && saved[5].empty());   // every_run 2
  const long k = 4;
  std::vector<double> values;
  ASSERT_EQ(ensemble.dispersions().draw(k, values), "");
  const ScenarioFlight flight(ensemble.scenario().make(values));
  const std::uint64_t seed = run_seed(3, k, RunStream::turbulence);
  auto controller = flight.make_controller(&seed);
  LogOptions log;
  log.component_forces = true;  // the default metrics' max_load_factor needs them
  const std::vector<std::string> names = flight.log_column_names(*controller, log);
  ASSERT_EQ(names, ensemble.log_columns());
  std::vector<double> expected, row(names.size());
  long sample = 0;
  const SampleSink sink = [&](const FlightCondition& fc, const StateVector& x) {
    flight.fill_log_row(*controller, fc, x, row.data(), log);
    if (sample++ % 2 == 0) {
      for (const long c : plan.indices()) expected.push_back(row[static_cast<std::size_t>(c)]);
    }
  };
  const SimResult single = flight.fly(*controller, sink, {}, nullptr, &seed);
  EXPECT_EQ(single.reason, StopReason::ground);
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(saved[4], expected);  // bit for bit
  EXPECT_NE(saved[4], saved[2]);  // another run differs
  EXPECT_LE(static_cast<long>(saved[4].size()), plan.max_samples() * 5);
}

TEST(Trajectories, DispersedDurationOrRateIsRefused) {
  const test::TempFiles files;
  const Ensemble ensemble(files.write("drop.yaml", test::drop_scenario(R"(monte_carlo:
  runs: 2
  dispersions:
    - {path: simulation.duration_s, distribution: uniform, low: 1, high: 2}
)", 1.5)));
  EXPECT_EQ(test::config_error_of([&] { ensemble.make_trajectory_plan({}); }),
            "trajectories: simulation.duration_s is dispersed: the saved samples per run are bounded by the nominal "
            "run's, so the trajectories need a fixed duration and output rate");
}

TEST(TrajectoryFile, RefusesTooLargeFilesAndBadPathsBeforeAnyRun) {
  if (!trajectory_files_supported()) {
    const TrajectoryPlan plan(columns({"h_m"}), kColumns, 10);
    EXPECT_THROW(TrajectoryFile("t.h5", plan, 0, 1), std::runtime_error);
    GTEST_SKIP() << "built without HDF5";
  }
  const test::TempFiles files;
  const std::string dir = files.write("x.txt", "");
  const std::filesystem::path folder = std::filesystem::path(dir).parent_path();
  // 10^6 runs x 10^4 samples x 2 columns x 8 bytes = 1.6e11 bytes > 2^30.
  const TrajectoryPlan big(columns({"h_m"}), kColumns, 10000);
  EXPECT_EQ(test::config_error_of([&] { TrajectoryFile((folder / "t.h5").string(), big, 0, 1000000); }),
            "trajectories: 1000000 saved runs x 10000 samples x 2 columns x 8 bytes = 1.6e+11 bytes: more than the "
            "1.074e+09 bytes a trajectory file may hold (save every k-th sample or every m-th run, or fewer columns)");
  EXPECT_FALSE(std::filesystem::exists(folder / "t.h5"));
  const TrajectoryPlan plan(columns({"h_m"}), kColumns, 10);
  EXPECT_THROW(TrajectoryFile(folder.string(), plan, 0, 1), std::runtime_error);  // a directory
  EXPECT_THROW(TrajectoryFile((folder / "missing" / "t.h5").string(), plan, 0, 1), std::runtime_error);
  EXPECT_THROW(TrajectoryFile(dir, plan, 0, 1, {dir}), std::runtime_error);  // an input
}

TEST(TrajectoryFile, AnInterruptedEnsembleLeavesOnlyAPartialFile) {
  if (!trajectory_files_supported()) GTEST_SKIP() << "built without HDF5";
  const test::TempFiles files;
  const std::filesystem::path folder = std::filesystem::path(files.write("x.txt", "")).parent_path();
  const TrajectoryPlan plan(columns({"h_m"}), kColumns, 10);
  const std::string path = (folder / "t.h5").string();
  {
    TrajectoryFile f(path, plan, 0, 3);
    RunRecord r;
    r.run = 1;
    r.trajectory = {0.0, 5.0, 0.1, 4.0};
    f.add(r);
    EXPECT_EQ(f.finish(false, 9), path + ".partial");
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE(std::filesystem::exists(path + ".partial"));
  TrajectoryFile g(path, plan, 0, 3);
  EXPECT_EQ(g.finish(true, 9), path);
  EXPECT_TRUE(std::filesystem::exists(path));
  // The HDF5 signature at offset 0 (the file is read back by h5py in tests/cli/mc_trajectories.sh).
  std::FILE* in = std::fopen(path.c_str(), "rb");
  ASSERT_NE(in, nullptr);
  unsigned char head[8] = {};
  EXPECT_EQ(std::fread(head, 1, 8, in), 8u);
  std::fclose(in);
  const unsigned char signature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  EXPECT_EQ(std::memcmp(head, signature, 8), 0);
}

}  // namespace
}  // namespace uavdyn
