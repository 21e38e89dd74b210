// uavdyn verify [--json] [--list] [CASE...]: runs the reference checks that ship with uavdyn (the
// NESC check-cases, the atmosphere, geodesy and Beard & McLain tables; uavdyn/verify/checks.hpp)
// against the installed digests and prints one line per check; exit 1 on any failure.
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "record_json.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/verify/checks.hpp"
#include "uavdyn/verify/verify_data.hpp"

namespace uavdyn::cli {

namespace {

struct VerifyCliOptions {
  std::vector<std::string> names;
  bool json = false;
  bool list = false;
};

constexpr const char* kRowFormat = "%-28s %-40s %11s %11s %-6s %s\n";

std::string number(double x) { return fmt::format("{:.3g}", x); }

void print_row(const VerifyCheck& check, const CheckResult& r) {
  if (!r.error.empty()) {
    std::printf(kRowFormat, r.id.c_str(), check.reference.c_str(), "-", "-", "ERROR", "(could not run: see below)");
  } else {
    std::printf(kRowFormat, r.id.c_str(), check.reference.c_str(), number(r.worst).c_str(),
                number(r.tolerance).c_str(), r.passed() ? "pass" : "FAIL",
                fmt::format("{} ({} compared{}{})", r.quantity, r.compared,
                            r.failed > 0 ? fmt::format(", {} outside", r.failed) : std::string(),
                            r.excused > 0 ? fmt::format(", {} excused", r.excused) : std::string())
                    .c_str());
  }
  std::fflush(stdout);
}

int run_verify(const VerifyCliOptions& o) {
  std::vector<VerifyCheck> checks;
  try {
    checks = select_verify_checks(o.names);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "error: verify: %s\n", printable_message(e.what()).c_str());
    return 2;
  }
  if (o.list) {
    for (const VerifyCheck& c : checks) {
      std::printf("%-28s %-40s %s\n", c.id.c_str(), c.reference.c_str(), c.title.c_str());
    }
    return 0;
  }
  const VerifyData data = find_verify_data();  // ConfigError: main prints it, status 1
  const auto start = std::chrono::steady_clock::now();
  if (!o.json) {
    std::printf("verify data (%s): %s, %s\n", data.origin.c_str(), data.nesc_dir.c_str(), data.reference_dir.c_str());
    std::printf(kRowFormat, "check", "reference", "worst", "tolerance", "result", "worst quantity");
  }
  std::vector<CheckResult> results;
  for (const VerifyCheck& c : checks) {
    results.push_back(c.run(data));
    if (!o.json) {
      print_row(c, results.back());
    }
  }
  std::size_t passed = 0;
  for (const CheckResult& r : results) {
    passed += r.passed() ? 1 : 0;
    if (!r.error.empty()) {
      std::fprintf(stderr, "error: %s: %s\n", r.id.c_str(), printable_message(r.error).c_str());
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (o.json) {
    Record rec = to_record(results);
    rec.add("nesc_dir", data.nesc_dir).add("reference_dir", data.reference_dir).add("data_origin", data.origin);
    std::printf("%s\n", to_json(rec).dump(2).c_str());
  } else {
    std::printf("%zu of %zu checks passed (%.1f s)\n", passed, results.size(), seconds);
  }
  return passed == results.size() ? 0 : 1;
}

}  // namespace

void register_verify_command(CLI::App& app) {
  auto* sub = app.add_subcommand("verify", "run the reference checks that ship with uavdyn (NESC check-cases, "
                                           "atmosphere, geodesy, Beard & McLain) and print one line per check");
  auto options = std::make_shared<VerifyCliOptions>();
  sub->add_option("CASE", options->names,
                  "checks to run: an id (nesc.Atmos_01), its short name (Atmos_01) or a group (nesc, atmosphere, "
                  "geodesy, beard_mclain); default: all");
  sub->add_flag("--json", options->json, "print the results as JSON instead of the table");
  sub->add_flag("--list", options->list, "list the checks (and their references) without running them");
  sub->footer(
      "Each line: the check, its reference, the worst comparison's distance from the reference and its "
      "tolerance (in the unit of the quantity named last), pass or FAIL (ERROR: its data could not be read). "
      "The data (the NESC scenarios and the reference digests) is looked for in $UAVDYN_DATA_DIR/verify, the "
      "installed share/uavdyn/verify, then the source tree (docs/verify.md).\n"
      "Exit status: 0 every check passed; 1 a check failed or could not read its data (the file and line on "
      "stderr), or no verify data was found; 2 a usage error (an unknown CASE).");
  set_action(sub, [options]() { return run_verify(*options); });
}

}  // namespace uavdyn::cli
