// The NESC F-16 package (examples/nesc/vehicles/F16_S119, NASA/TM-2015-218675): every file loads and
// compiles, and every staticShot of the files that have checkData (F16_aero.dml: 16 shots,
// F16_prop.dml: 9) gives each checkOutput within the tolerance the file states (absolute, 1e-6 for
// the aero coefficients; the file's authors generated them with their own tools, so this is an
// independent reference). The internalValues are checked too, within the shot's smallest output
// tolerance. A perturbed table value or formula must make a shot fail.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "allocation_counter.hpp"
#include "uavdyn/daveml/check_data.hpp"
#include "uavdyn/daveml/parse.hpp"
#include "uavdyn/io/daveml_file.hpp"
#include "uavdyn/io/input_file.hpp"

namespace uavdyn::daveml {
namespace {

std::string f16(const std::string& name) {
  return std::string(UAVDYN_SOURCE_DIR) + "/examples/nesc/vehicles/F16_S119/" + name;
}

int failures(const std::vector<CheckOutcome>& outcomes, bool internal) {
  int bad = 0;
  for (const CheckOutcome& o : outcomes) {
    if (o.internal == internal && !o.passed()) {
      ++bad;
      ADD_FAILURE() << o.shot << ": " << o.variable << " (line " << o.line << ") = " << o.actual << ", expected "
                    << o.expected << " +- " << o.tol;
    }
  }
  return bad;
}

int count(const std::vector<CheckOutcome>& outcomes, bool internal) {
  int n = 0;
  for (const CheckOutcome& o : outcomes) {
    n += o.internal == internal ? 1 : 0;
  }
  return n;
}

TEST(F16CheckData, AeroEveryStaticShotWithinItsTolerance) {
  const DavemlModel m = load_daveml(f16("F16_aero.dml"));
  ASSERT_EQ(m.document.shots.size(), 16U);
  const auto outcomes = run_check_data(m.program, m.document);
  EXPECT_EQ(count(outcomes, false), 16 * 9);  // 3 reference lengths/area + 6 coefficients per shot
  EXPECT_EQ(failures(outcomes, false), 0);
}

TEST(F16CheckData, AeroInternalValuesWithinTheOutputTolerance) {
  const DavemlModel m = load_daveml(f16("F16_aero.dml"));
  const auto outcomes = run_check_data(m.program, m.document);
  EXPECT_GT(count(outcomes, true), 16 * 40);
  EXPECT_EQ(failures(outcomes, true), 0);
}

TEST(F16CheckData, PropEveryStaticShotWithinItsTolerance) {
  const DavemlModel m = load_daveml(f16("F16_prop.dml"));
  ASSERT_EQ(m.document.shots.size(), 9U);
  const auto outcomes = run_check_data(m.program, m.document);
  EXPECT_EQ(count(outcomes, false), 9 * 6);  // 3 forces, 3 moments
  EXPECT_EQ(failures(outcomes, false), 0);
  EXPECT_EQ(failures(outcomes, true), 0);
}

TEST(F16CheckData, EveryFileOfThePackageCompiles) {
  for (const char* name : {"F16_aero.dml", "F16_prop.dml", "F16_inertia.dml", "F16_control.dml", "F16_gnc.dml"}) {
    SCOPED_TRACE(name);
    const DavemlModel m = load_daveml(f16(name));
    EXPECT_GT(m.program.variable_count(), 5);
    EXPECT_FALSE(m.program.outputs().empty());
  }
}

TEST(F16CheckData, InertiaOutputsAreTheStevensLewisValues) {
  // F16_inertia.dml has no checkData: its constants against Stevens & Lewis Table 3.6-3 and the
  // CG offset formula of the file, (35 - x_cg%) cbar / 100, worked by hand.
  const DavemlModel m = load_daveml(f16("F16_inertia.dml"));
  ProgramData d = m.program.make_data();
  d.values[static_cast<std::size_t>(m.program.index("CG_PCT_MAC"))] = 30.0;
  m.program.evaluate(d);
  EXPECT_DOUBLE_EQ(d.values[static_cast<std::size_t>(m.program.index("XIXX"))], 9496.0);
  EXPECT_DOUBLE_EQ(d.values[static_cast<std::size_t>(m.program.index("XIZX"))], 982.0);
  EXPECT_DOUBLE_EQ(d.values[static_cast<std::size_t>(m.program.index("XMASS"))], 637.1595);
  EXPECT_NEAR(d.values[static_cast<std::size_t>(m.program.index("DXCG"))], 5.0 * 11.32 / 100.0, 1e-12);
}

TEST(F16CheckData, GncAtan2CsymbolEvaluates) {
  // The only csymbol of the package: baseChiCmdEquatorIDL = -atan2(N, E) 180 / 3.14159265.
  const DavemlModel m = load_daveml(f16("F16_gnc.dml"));
  const Program& p = m.program;
  ProgramData d = p.make_data();
  d.values[static_cast<std::size_t>(p.index("ownshipN_deg"))] = 0.01;
  d.values[static_cast<std::size_t>(p.index("ownshipE_deg"))] = 0.02;
  p.evaluate(d);
  const double n = d.values[static_cast<std::size_t>(p.index("ownshipN_ft"))];
  const double e = d.values[static_cast<std::size_t>(p.index("ownshipE_ft"))];
  ASSERT_TRUE(std::isfinite(n) && std::isfinite(e));
  EXPECT_NEAR(d.values[static_cast<std::size_t>(p.index("baseChiCmdEquatorIDL"))],
              -std::atan2(n, e) * 180.0 / 3.14159265, 1e-9);
}

/// The aero file's text with the first occurrence of `from` replaced by `to`.
Document perturbed(const std::string& from, const std::string& to) {
  std::string text = read_input_file(f16("F16_aero.dml"));
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  return parse_document(text, "F16_aero.dml (perturbed)");
}

TEST(F16CheckData, APerturbedTableValueFailsAShot) {
  // The CZ0 value at alpha = 5 deg changed from -.416 to -.426: the "Nominal" shot (alpha 5)
  // and those near it must fail; the check can fail.
  const Document doc = perturbed("-.100,-.416,-.731", "-.100,-.426,-.731");
  const auto outcomes = run_check_data(Program::compile(doc), doc);
  int bad = 0;
  for (const CheckOutcome& o : outcomes) {
    bad += (!o.internal && !o.passed()) ? 1 : 0;
  }
  EXPECT_GT(bad, 0);
}

TEST(F16CheckData, APerturbedFormulaFailsAShot) {
  // cy0's beta coefficient -0.02 changed to -0.03.
  const Document doc = perturbed("<cn>-0.02</cn>", "<cn>-0.03</cn>");
  const auto outcomes = run_check_data(Program::compile(doc), doc);
  int bad = 0;
  for (const CheckOutcome& o : outcomes) {
    bad += (!o.internal && !o.passed() && o.variable == "aeroBodyForceCoefficient_Y") ? 1 : 0;
  }
  EXPECT_GT(bad, 0);
}

TEST(F16CheckData, AeroEvaluationAllocatesNothing) {
  const DavemlModel m = load_daveml(f16("F16_aero.dml"));
  const Program& p = m.program;
  ProgramData d = p.make_data();
  const int alpha = p.index("alpha");
  const int vt = p.index("vt");
  for (const int i : p.inputs()) {
    d.values[static_cast<std::size_t>(i)] = 0.0;
  }
  d.values[static_cast<std::size_t>(vt)] = 500.0;
  test::start_counting_allocations();
  for (int k = 0; k < 100; ++k) {
    d.values[static_cast<std::size_t>(alpha)] = -12.0 + 0.6 * k;  // through and past the table
    p.evaluate(d);
  }
  EXPECT_EQ(test::stop_counting_allocations(), 0);
  EXPECT_TRUE(std::isfinite(d.values[static_cast<std::size_t>(p.index("cz"))]));
}

}  // namespace
}  // namespace uavdyn::daveml
