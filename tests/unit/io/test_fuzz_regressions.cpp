// The fuzz inputs in the normal suite (docs/fuzzing.md): every file of fuzz/regressions/<target>/
// (inputs that once crashed a fuzzer, and hostile cases: empty, binary, huge numbers, deep
// nesting, many states) and of the seed corpus fuzz/corpus/<target>/ goes through the entry
// function of its fuzz target (fuzz/entries/fuzz_entries.hpp), under this build's compiler. Each
// must load or be refused with a ConfigError that says why; a crash, a sanitizer report or
// another exception fails the test. The seeds of the YAML and CSV readers must load. A few
// hostile inputs too large to keep as files are made here.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_entries.hpp"

namespace uavdyn::fuzz {
namespace {

namespace fs = std::filesystem;

const fs::path kFuzzDir = fs::path(UAVDYN_SOURCE_DIR) / "fuzz";

using Feed = std::function<Outcome(std::string_view)>;

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The files of a folder, sorted (so that a failure names the same file every run).
std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file()) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// Feeds every regression file of `target`: each loads or has a message.
void check_regressions(const std::string& target, const Feed& feed) {
  const std::vector<fs::path> files = files_in(kFuzzDir / "regressions" / target);
  ASSERT_FALSE(files.empty()) << target;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const Outcome outcome = feed(read_bytes(file));
    EXPECT_TRUE(outcome.loaded || !outcome.error.empty());
  }
}

/// Feeds every seed of `target`: each loads (when `must_load`) or has a message.
void check_corpus(const std::string& target, const Feed& feed, bool must_load) {
  const std::vector<fs::path> files = files_in(kFuzzDir / "corpus" / target);
  ASSERT_FALSE(files.empty()) << target;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const Outcome outcome = feed(read_bytes(file));
    if (must_load) {
      EXPECT_TRUE(outcome.loaded) << outcome.error;
    } else {
      EXPECT_TRUE(outcome.loaded || !outcome.error.empty());
    }
  }
}

TEST(FuzzRegressions, Scenario) { check_regressions("scenario", feed_scenario); }
TEST(FuzzRegressions, Airframe) { check_regressions("airframe", feed_airframe); }
TEST(FuzzRegressions, ControlTable) { check_regressions("control_table", feed_control_table); }
TEST(FuzzRegressions, GeodesyLines) { check_regressions("geodesy_lines", feed_geodesy_lines); }
TEST(FuzzRegressions, CsvLog) { check_regressions("csv_log", feed_csv_log); }

TEST(FuzzCorpus, SeedsLoad) {
  check_corpus("scenario", feed_scenario, true);
  check_corpus("airframe", feed_airframe, true);
  check_corpus("control_table", feed_control_table, true);
  check_corpus("csv_log", feed_csv_log, true);
  check_corpus("geodesy_lines", feed_geodesy_lines, false);  // each file suits one filter of four
}

/// A vehicle whose table has 4 axes of 65536 breakpoints: 2^64 grid points, a product that wraps
/// around to 0 in 64 bits. The breakpoints are written once and aliased (YAML anchor).
TEST(FuzzHostile, TableGridWhoseSizeWrapsAround) {
  std::string bp = "[";
  for (int i = 0; i < 65536; ++i) {
    if (i > 0) {
      bp += ',';
    }
    bp += std::to_string(i);  // appended, not (i ? "," : "") + ...: GCC 12 warns on that under LTO
  }
  bp += "]";
  const std::string text =
      "name: wrap\nmass_kg: 1\ninertia_kgm2: {Ixx: 1, Iyy: 1, Izz: 1}\n"
      "reference: {area_m2: 1, span_m: 1, chord_m: 1}\naerodynamics:\n  model: table\n  C_L:\n"
      "    - axes:\n        - {variable: alpha, breakpoints_deg: &b " +
      bp +
      "}\n        - {variable: beta, breakpoints_deg: *b}\n        - {variable: elevator, breakpoints_deg: *b}\n"
      "        - {variable: aileron, breakpoints_deg: *b}\n      values: []\n";
  const Outcome outcome = feed_airframe(text);
  ASSERT_FALSE(outcome.loaded);
  EXPECT_NE(outcome.error.find("more than the limit"), std::string::npos) << outcome.error;
}

/// 10,000 nested flow sequences and mappings, and both mixed.
TEST(FuzzHostile, DeepNesting) {
  for (const std::string& unit : {std::string("["), std::string("{a: "), std::string("[{a: ")}) {
    std::string text;
    for (int i = 0; i < 10000; ++i) {
      text += unit;
    }
    for (const Feed& feed : {Feed(feed_scenario), Feed(feed_airframe)}) {
      const Outcome outcome = feed(text);
      EXPECT_TRUE(!outcome.loaded && !outcome.error.empty()) << unit;
    }
  }
}

/// yaml-cpp 0.7's YAML::LoadAll never returned on "," (found by fuzz_scenario; fixed in
/// parse_yaml_text, src/io/internal/yaml_reader.cpp): now a ConfigError "malformed YAML".
TEST(FuzzRegressions, YamlLoadAllStallIsMalformedYaml) {
  for (const char* file :
       {"scenario/yaml_load_all_stall_min.yaml", "scenario/yaml_load_all_stall.yaml",
        "scenario/yaml_load_all_stall_second_document.yaml", "airframe/yaml_load_all_stall_after_blank.yaml"}) {
    SCOPED_TRACE(file);
    const std::string text = read_bytes(kFuzzDir / "regressions" / file);
    for (const Feed& feed : {Feed(feed_scenario), Feed(feed_airframe)}) {
      const Outcome outcome = feed(text);
      EXPECT_FALSE(outcome.loaded);
      EXPECT_NE(outcome.error.find("fuzz.yaml"), std::string::npos) << outcome.error;
    }
  }
}

// ---- findings fixed --------------------------------------------------------------------------

/// A table whose times or values span more than DBL_MAX: ControlTimeline's interpolation
/// (src/sim/control_timeline.cpp) overflowed and gave a NaN command between the rows; the entry
/// now requires every command at and between the rows to be finite.
TEST(FuzzFindings, ControlTableSpanOverflowGivesFiniteCommands) {
  const std::string text = read_bytes(kFuzzDir / "regressions" / "control_table" / "huge_values.csv");
  EXPECT_TRUE(feed_control_table(text).loaded);
}

}  // namespace
}  // namespace uavdyn::fuzz
