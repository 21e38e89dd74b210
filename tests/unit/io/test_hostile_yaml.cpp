// The YAML readers on hostile input (issue 13, class 5): tags are not a way around the number
// rule, a nesting too deep is named as such, bytes of binary input are never printed back raw,
// and a scenario or vehicle path that is not a regular file says what it is.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <string>

#include "temp_files.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/core/printable.hpp"
#include "uavdyn/io/scenario.hpp"
#include "uavdyn/io/scenario_text.hpp"

namespace uavdyn {
namespace {

const std::string kGood = R"(vehicle:
  name: test ball
  mass_kg: 2.0
  inertia_kgm2: {Ixx: 0.1, Iyy: 0.2, Izz: 0.25}
  reference: {area_m2: 0.5, span_m: 2.0, chord_m: 0.25}
  aerodynamics: {model: constant, C_D: 0.05}
earth: {model: flat}
gravity: {model: constant}
atmosphere: {model: constant}
initial:
  position: {north_m: 10, east_m: 20, down_m: -100}
  velocity: {airspeed_mps: 25, alpha_deg: 2}
simulation:
  duration_s: 10
)";

std::string error_of(const std::string& text) {
  try {
    load_scenario_from_string(text, "s.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string with(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test bug: '" << from << "' not in the text";
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(HostileYaml, ExplicitTagsAreNotNumbersOrBooleans) {
  ASSERT_EQ(error_of(kGood), "(no error)");
  EXPECT_EQ(error_of(with(kGood, "duration_s: 10", "duration_s: !!str 10")),
            "s.yaml:14: simulation.duration_s: expected a plain number, got a value with the YAML tag "
            "tag:yaml.org,2002:str (write the number without a tag)");
  EXPECT_NE(error_of(with(kGood, "duration_s: 10", "duration_s: !!float 10")).find("expected a plain number"),
            std::string::npos);
  EXPECT_NE(error_of(with(kGood, "duration_s: 10", "duration_s: !custom 10")).find("the YAML tag !custom"),
            std::string::npos);
  EXPECT_NE(error_of(with(kGood, "duration_s: 10", "duration_s: \"10\"")).find("the quoted string \"10\""),
            std::string::npos);
  EXPECT_NE(error_of(kGood + "output: {component_forces: !!str true}\n").find("expected true or false"),
            std::string::npos);
  EXPECT_NE(error_of(with(kGood, "duration_s: 10", "!!str duration_s: 10")).find("keys must be plain words"),
            std::string::npos);
}

TEST(HostileYaml, TooDeepANestingIsNamedNotBadFile) {
  const std::string deep = "simulation: " + std::string(10000, '[') + std::string(10000, ']') + "\n";
  const std::string msg = error_of(deep);
  EXPECT_NE(msg.find("malformed YAML: nested too deeply"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("bad file"), std::string::npos) << msg;
  std::string maps = "a: ";
  for (int i = 0; i < 10000; ++i) {
    maps += "{a: ";
  }
  maps += "1" + std::string(10000, '}') + "\n";
  EXPECT_NE(error_of(maps).find("nested too deeply"), std::string::npos);
  std::string block;  // block style: each level indented one more
  for (int i = 0; i < 3000; ++i) {
    block += std::string(static_cast<std::size_t>(i), ' ') + "-\n";
  }
  EXPECT_NE(error_of(block).find("nested too deeply"), std::string::npos);
}

// yaml-cpp 0.7's LoadAll loops for ever on a text that starts with a flow indicator outside a flow
// collection (found by fuzz_scenario: ",!foe\xe8shcicl"). These texts must fail, and at once.
TEST(HostileYaml, TextsThatHangYamlCppsLoadAllFailAtOnce) {
  for (const std::string text : {",a", ",!foe\xe8shcicl", "!a,", ", !a", ",{", ",]"}) {
    const std::string msg = error_of(text);
    EXPECT_NE(msg.find("s.yaml:1: malformed YAML"), std::string::npos) << printable(text) << ": " << msg;
  }
  EXPECT_EQ(error_of("a: 1\n---\nb: 2\n---\nc: 3\n"),
            "s.yaml: holds 3 YAML documents (separated by ---): expected one");
}

TEST(HostileYaml, BinaryBytesAreEscapedInMessages) {
  const std::string key_msg = error_of(kGood + "\x1b[31mred\x07: 1\n");
  EXPECT_NE(key_msg.find("unknown key '\\x1b[31mred\\x07'"), std::string::npos) << key_msg;
  const std::string value_msg = error_of(with(kGood, "duration_s: 10", "duration_s: \x1b]0;x\x07"));
  EXPECT_NE(value_msg.find("simulation.duration_s = \\x1b]0;x\\x07: expected a number"), std::string::npos)
      << value_msg;
  const std::string garbage =
      error_of(std::string("\x7f"
                           "ELF\x02\x01\x01\0\0\0",
                           10));
  for (const char c : garbage) {
    EXPECT_TRUE(c >= 0x20 && c < 0x7f) << "raw byte " << static_cast<int>(static_cast<unsigned char>(c))
                                       << " in: " << printable(garbage);
  }
  EXPECT_EQ(printable("a\\b\n\xff", 80), "a\\\\b\\x0a\\xff");
  EXPECT_EQ(printable(std::string(100, 'x'), 10), "xxxxxxxxxx...");
}

TEST(HostileYaml, PathsThatAreNotRegularFilesSayWhatTheyAre) {
  const test::TempFiles files;
  for (const std::string& path : {files.dir(), std::string("/dev/zero"), std::string("/dev/urandom")}) {
    for (const auto& load : {+[](const std::string& p) { (void)load_scenario(p); },
                             +[](const std::string& p) { (void)load_vehicle(p); }}) {
      try {
        load(path);
        ADD_FAILURE() << path << " was read";
      } catch (const ConfigError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(path + ": is a"), std::string::npos) << msg;
        EXPECT_NE(msg.find("not a regular file"), std::string::npos) << msg;
        EXPECT_EQ(msg.find("not found"), std::string::npos) << msg;
      }
    }
  }
  const std::string fifo = files.dir() + "/fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string scenario = files.write("s.yaml", "vehicle: fifo.yaml\n" + kGood.substr(kGood.find("earth:")));
  try {
    (void)load_scenario(scenario);
    ADD_FAILURE() << "a FIFO was read as the vehicle";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("vehicle file " + fifo + " is a FIFO (named pipe), not a regular file"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace uavdyn
