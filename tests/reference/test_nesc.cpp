// NASA NESC atmospheric check-cases 1 to 16 (NASA/TM-2015-218675), through the library's
// comparison (uavdyn/verify/nesc.hpp, the one `uavdyn verify` runs): each scenario of
// examples/nesc/ is flown and compared, every 5 s, with the published trajectories of the six
// simulation tools through the digest tests/data/nesc/Atmos_NN_samples.csv (a copy of
// ../shared/refdata/nesc_checkcases/samples/). uavdyn's value must lie inside the envelope of the
// tools (their min..max at that time), widened by the per-variable tolerance of
// nesc_variable_rules() (each with its reason there).
//
// The comparison must be able to fail: PerturbedSampleFails moves one tool value of one digest
// row so that the envelope no longer holds uavdyn's value, and checks that exactly that row is
// reported.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <set>
#include <string>

#include "uavdyn/io/scenario.hpp"
#include "uavdyn/verify/nesc.hpp"

namespace uavdyn {
namespace {

const VerifyData kSourceData = source_tree_verify_data(UAVDYN_SOURCE_DIR);

class NescCheckCase : public ::testing::TestWithParam<NescCase> {};

TEST_P(NescCheckCase, InsideTheEnvelopeOfTheNasaTools) {
  const NescCase& c = GetParam();
  const NescComparison r = compare_nesc_case(c, kSourceData);
  ASSERT_EQ(r.check.error, "");
  for (const NescMiss& m : r.misses) {
    ADD_FAILURE() << c.id << " t = " << m.time << " s " << m.variable << ": uavdyn " << m.uavdyn
                  << ", tools' envelope of differences [" << m.lo << ", " << m.hi << "], outside by " << m.excess
                  << " > tolerance " << m.tolerance;
  }
  // Excused samples (known differences of the F-16's closed loop, uavdyn/verify/nesc.hpp) are
  // reported with their reason, not failed.
  for (const NescMiss& m : r.excused) {
    std::cout << c.id << " EXCUSED t = " << m.time << " s " << m.variable << ": outside by " << m.excess
              << " > tolerance " << m.tolerance << " (" << m.reason.substr(0, m.reason.find(':')) << ")\n";
  }
  EXPECT_EQ(r.check.excused, r.excused.size());
  EXPECT_GT(r.check.compared, 50u);
  EXPECT_EQ(r.check.failed, r.misses.size());
  EXPECT_TRUE(r.check.passed());
  // Summary for the notes: worst distance outside the envelope (before the tolerance) and from the
  // tools' mean.
  for (const auto& [name, excess] : r.worst_excess) {
    std::cout << c.id << " " << name << ": outside envelope " << excess << ", |uavdyn - mean| "
              << r.worst_from_mean.at(name) << "\n";
  }
  std::cout << c.id << " worst: " << r.check.quantity << " " << r.check.worst << " (tolerance " << r.check.tolerance
            << ")\n";
}

INSTANTIATE_TEST_SUITE_P(Atmospheric, NescCheckCase, ::testing::ValuesIn(nesc_cases()),
                         [](const ::testing::TestParamInfo<NescCase>& p) { return p.param.id; });

TEST(NescComparison, PerturbedSampleFails) {
  // Atmos_01 at t = 30 s: altitude. Every tool's value moved 1 ft up puts uavdyn's value 1 ft
  // below the envelope (a thousand times the 1e-3 ft tolerance).
  const NescCase& c = nesc_cases().front();
  const Scenario scenario = load_scenario(kSourceData.nesc(c.scenario));
  std::vector<NescSample> samples = read_nesc_samples(kSourceData.reference(c.samples));
  const NescComparison good = compare_nesc(c, scenario, samples);
  ASSERT_TRUE(good.check.passed()) << good.check.error;
  std::size_t moved = 0;
  for (NescSample& s : samples) {
    if (s.variable == "altitudeMsl_ft" && s.time == 30.0) {
      for (double& v : s.sims) {
        v += 1.0;
      }
      ++moved;
    }
  }
  ASSERT_EQ(moved, 1u);
  const NescComparison bad = compare_nesc(c, scenario, samples);
  EXPECT_FALSE(bad.check.passed());
  ASSERT_EQ(bad.misses.size(), 1u);
  EXPECT_EQ(bad.misses[0].variable, "altitudeMsl_ft");
  EXPECT_EQ(bad.misses[0].time, 30.0);
  EXPECT_NEAR(bad.misses[0].excess, 1.0, 2e-3);  // 1 ft, less uavdyn's place inside the old envelope
  EXPECT_EQ(bad.check.failed, 1u);
  EXPECT_EQ(bad.check.quantity, "altitudeMsl_ft at t = 30 s");
  EXPECT_NEAR(bad.check.worst, 1.0, 2e-3);
}

TEST(NescComparison, CaseTableNamesItsFiles) {
  // Every case's scenario and digest exist in the source tree; ids are unique.
  std::set<std::string> ids;
  for (const NescCase& c : nesc_cases()) {
    EXPECT_TRUE(ids.insert(c.id).second) << c.id;
    EXPECT_NO_THROW(read_nesc_samples(kSourceData.reference(c.samples))) << c.id;
    EXPECT_NO_THROW(load_scenario(kSourceData.nesc(c.scenario))) << c.id;
  }
  EXPECT_EQ(ids.size(), 18u);  // Atmos_01 to _10, 11, 12, 13p1 to 13p4, 15, 16
}

}  // namespace
}  // namespace uavdyn
