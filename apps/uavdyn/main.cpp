// uavdyn command-line tool: parses the command line and dispatches to one subcommand file each.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "uavdyn: six-degree-of-freedom flight dynamics of fixed-wing UAVs.\n"
      "Angles on the command line are in degrees, lengths in metres; see docs/notation.md.",
      "uavdyn"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "uavdyn 0.1.0");
  app.footer(
      "Units are in the column and option names: _deg degrees, _m metres, _mps metres per second.\n"
      "Run 'uavdyn COMMAND --help' for the input and output of each command.\n"
      "Exit status: 0 ok, 1 runtime error (e.g. a bad input line), 2 usage error.");
  // Usage errors, like runtime errors, start with "error:" (CONVENTIONS: Errors).
  app.failure_message([](const CLI::App* a, const CLI::Error& e) {
    return "error: " + CLI::FailureMessage::simple(a, e);
  });
  uavdyn::cli::register_geo_commands(app);
  uavdyn::cli::register_frames_demo_command(app);
  uavdyn::cli::register_sim_command(app);
  uavdyn::cli::register_trim_command(app);
  uavdyn::cli::register_linearize_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;  // usage errors exit 2 (CONVENTIONS: Errors)
  }
  try {
    return uavdyn::cli::run_selected(app);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
