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
  app.set_version_flag("--version", "uavdyn " UAVDYN_VERSION);  // the project version (CMakeLists.txt)
  uavdyn::cli::register_geo_commands(app);
  uavdyn::cli::register_frames_demo_command(app);
  uavdyn::cli::register_sim_command(app);
  uavdyn::cli::register_mc_command(app);
  uavdyn::cli::register_trim_command(app);
  uavdyn::cli::register_linearize_command(app);
  uavdyn::cli::register_qualities_command(app);
  uavdyn::cli::register_autopilot_command(app);
  uavdyn::cli::register_sitl_command(app);
  uavdyn::cli::register_performance_command(app);
  uavdyn::cli::register_import_command(app);
  uavdyn::cli::register_verify_command(app);
  // Set after the commands are added: CLI11 copies a parent's footer into each new subcommand,
  // where "Run 'uavdyn COMMAND --help'" would end that command's own help.
  app.footer(
      "Units are in the column and option names: _deg degrees, _m metres, _mps metres per second.\n"
      "Run 'uavdyn COMMAND --help' for the input and output of each command.\n"
      "Exit status: 0 ok, 1 runtime error (e.g. a bad input line), 2 usage error.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Usage errors exit 2, with "error:" and the true reason (CONVENTIONS: Errors); --help wins
    // over a bad argument beside it.
    return uavdyn::cli::report_parse_error(app, e, uavdyn::cli::asks_for_help(argc, argv));
  }
  try {
    return uavdyn::cli::run_selected(app);
  } catch (const std::exception& e) {
    // Library messages quote their input escaped already; this catches any raw byte left.
    std::fprintf(stderr, "error: %s\n", uavdyn::cli::printable_message(e.what()).c_str());
    return 1;
  }
}
