// Tests of uavdyn/verify/checks.hpp and check_result.hpp: the list of checks, their selection by
// name (ids, short names, groups, the did-you-mean of an unknown one) and the results' records.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "config_error.hpp"
#include "uavdyn/verify/checks.hpp"
#include "uavdyn/verify/nesc.hpp"

namespace uavdyn {
namespace {

std::vector<std::string> ids(const std::vector<VerifyCheck>& checks) {
  std::vector<std::string> out;
  for (const VerifyCheck& c : checks) {
    out.push_back(c.id);
  }
  return out;
}

TEST(VerifyChecks, EveryNescCaseAndEveryTable) {
  const std::vector<std::string> all = ids(verify_checks());
  ASSERT_EQ(all.size(), nesc_cases().size() + 3);
  for (std::size_t i = 0; i < nesc_cases().size(); ++i) {
    EXPECT_EQ(all[i], std::string("nesc.") + nesc_cases()[i].id);
  }
  EXPECT_EQ(all[all.size() - 3], "atmosphere.us1976_pdas");
  EXPECT_EQ(all[all.size() - 2], "geodesy.wgs84_geographiclib");
  EXPECT_EQ(all[all.size() - 1], "beard_mclain.mavsim_chap4");
  for (const VerifyCheck& c : verify_checks()) {
    EXPECT_FALSE(c.reference.empty()) << c.id;
    EXPECT_FALSE(c.title.empty()) << c.id;
    EXPECT_TRUE(static_cast<bool>(c.run)) << c.id;
  }
}

TEST(VerifyChecks, SelectionByIdShortNameAndGroup) {
  EXPECT_EQ(select_verify_checks({}).size(), verify_checks().size());
  // In the list's order, each once, letter case ignored.
  EXPECT_EQ(ids(select_verify_checks({"geodesy", "ATMOS_03", "nesc.Atmos_03", "Atmos_01"})),
            (std::vector<std::string>{"nesc.Atmos_01", "nesc.Atmos_03", "geodesy.wgs84_geographiclib"}));
  EXPECT_EQ(select_verify_checks({"nesc"}).size(), nesc_cases().size());
  EXPECT_EQ(ids(select_verify_checks({"mavsim_chap4"})), (std::vector<std::string>{"beard_mclain.mavsim_chap4"}));
}

TEST(VerifyChecks, UnknownNameSaysTheClosest) {
  const std::string msg = test::config_error_of([] { select_verify_checks({"geodesy", "Atmos_1"}); });
  EXPECT_EQ(msg.rfind("unknown check 'Atmos_1' (did you mean 'Atmos_01'?); groups: nesc, atmosphere, geodesy, "
                      "beard_mclain; checks: nesc.Atmos_01, ",
                      0),
            0u)
      << msg;
  EXPECT_NE(msg.find("beard_mclain.mavsim_chap4"), std::string::npos) << msg;
  const std::string far = test::config_error_of([] { select_verify_checks({"zzzzzzzz"}); });
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
  EXPECT_NE(test::config_error_of([] { select_verify_checks({""}); }), "(no ConfigError)");
  EXPECT_NE(test::config_error_of([] { select_verify_checks({"."}); }), "(no ConfigError)");
  // Bytes from the command line are shown escaped.
  EXPECT_NE(test::config_error_of([] { select_verify_checks({"a\x1b[2J"}); }).find("'a\\x1b[2J'"), std::string::npos);
}

TEST(CheckResult, PassedNeedsAComparisonAndNoError) {
  CheckResult r;
  EXPECT_FALSE(r.passed());  // nothing compared
  r.compared = 3;
  EXPECT_TRUE(r.passed());
  r.failed = 1;
  EXPECT_FALSE(r.passed());
  r.failed = 0;
  r.error = "x.csv:3: bad";
  EXPECT_FALSE(r.passed());
}

TEST(CheckResult, Records) {
  CheckResult a;
  a.id = "geodesy.x";
  a.reference = "ref";
  a.quantity = "q (m)";
  a.worst = 1e-9;
  a.tolerance = 1e-8;
  a.compared = 4;
  CheckResult b = a;
  b.id = "nesc.y";
  b.error = "file:2: bad";
  b.worst = std::nan("");
  const Record one = to_record(a);
  std::vector<std::string> names;
  for (const auto& f : one.fields()) {
    names.push_back(f.first);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"id", "reference", "quantity", "worst", "tolerance", "compared", "failed",
                                             "excused", "passed", "error"}));
  EXPECT_EQ(one.at("passed").get<bool>(), true);
  EXPECT_TRUE(one.at("error").holds<RecordNull>());
  const Record all = to_record(std::vector<CheckResult>{a, b});
  EXPECT_EQ(all.at("passed").get<bool>(), false);
  EXPECT_EQ(all.at("failed").get<std::vector<std::string>>(), (std::vector<std::string>{"nesc.y"}));
  const auto& checks = all.at("checks").get<std::vector<Record>>();
  ASSERT_EQ(checks.size(), 2u);
  EXPECT_EQ(checks[1].at("error").get<std::string>(), "file:2: bad");
  EXPECT_TRUE(checks[1].at("worst").holds<RecordNull>());  // NaN: null in JSON
  EXPECT_EQ(to_record(std::vector<CheckResult>{}).at("passed").get<bool>(), false);  // nothing run
}

}  // namespace
}  // namespace uavdyn
