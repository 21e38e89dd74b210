// uavdyn command-line tool: parses the command line and dispatches to one subcommand file each.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <initializer_list>
#include <string_view>

#include "commands.hpp"

namespace {

/// The subcommands by name, in the order of the help's list.
struct Command {
  std::initializer_list<std::string_view> names;
  void (*add)(CLI::App&);
};
const Command kCommands[] = {
    {{"geo2ecef", "ecef2geo", "geo2ned", "ned2geo"}, uavdyn::cli::register_geo_commands},
    {{"frames-demo"}, uavdyn::cli::register_frames_demo_command},
    {{"sim"}, uavdyn::cli::register_sim_command},
    {{"mc"}, uavdyn::cli::register_mc_command},
    {{"trim"}, uavdyn::cli::register_trim_command},
    {{"linearize"}, uavdyn::cli::register_linearize_command},
    {{"qualities"}, uavdyn::cli::register_qualities_command},
    {{"autopilot"}, uavdyn::cli::register_autopilot_command},
    {{"sitl"}, uavdyn::cli::register_sitl_command},
    {{"performance"}, uavdyn::cli::register_performance_command},
    {{"import"}, uavdyn::cli::register_import_command},
    {{"verify"}, uavdyn::cli::register_verify_command},
};

/// Adds the command named by `first` (the first argument) alone when there is one: building every
/// command's options was a tenth of `uavdyn sim`'s start-up (issue #22). Otherwise (no command,
/// an option first, a misspelt name) all of them, for the help's list and the did-you-mean.
void register_commands(CLI::App& app, std::string_view first) {
  for (const Command& c : kCommands) {
    if (std::find(c.names.begin(), c.names.end(), first) != c.names.end()) {
      c.add(app);
      return;
    }
  }
  for (const Command& c : kCommands) {
    c.add(app);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "uavdyn: six-degree-of-freedom flight dynamics of fixed-wing UAVs.\n"
      "Angles on the command line are in degrees, lengths in metres; see docs/notation.md.",
      "uavdyn"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "uavdyn " UAVDYN_VERSION);  // the project version (CMakeLists.txt)
  register_commands(app, argc > 1 ? std::string_view(argv[1]) : std::string_view());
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
