#pragma once
// Registration of the CLI subcommands. Each subcommand file adds its CLI11 subcommand and the
// action to run when it is selected; main() parses and then runs the selected action. Also the
// front end's shared pieces: the checks of input-file arguments, the report of a command line
// that does not parse, and text made safe to print.
#include <CLI/CLI.hpp>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace uavdyn::cli {

/// What a subcommand does once parsed; returns the process exit status (0 ok, 1 runtime error).
using Action = std::function<int()>;

/// Attaches `action` to the subcommand `sub`.
void set_action(const CLI::App* sub, Action action);

/// Runs the action of the subcommand that was parsed.
int run_selected(const CLI::App& app);

/// Reports a command line that did not parse and returns the exit status (CONVENTIONS: Errors):
/// help and version go to stdout with status 0; a usage error writes "error: ..." to stderr with
/// status 2: "unknown command 'simm' (did you mean 'sim'?); commands: ...", "no command given;
/// commands: ...", "sim: unexpected argument 'b.yaml'", "sim: unknown option '--quite' (did you
/// mean '--quiet'?)", "trim: unknown option '--altitude-m' (renamed: use '--h-m')" (an old
/// spelling, uavdyn/core/renamed_name.hpp), or CLI11's own message after the command's name; then
/// where to find help ("Run 'uavdyn sim --help' ..."). Text from the command line is shown with printable(). With
/// `help_asked` (asks_for_help), a usage error gives way to the help of the command instead
/// (stdout, status 0), so that `uavdyn sim /dev/zero --help` shows sim's help.
int report_parse_error(const CLI::App& app, const CLI::ParseError& e, bool help_asked);

/// True when the command line holds -h or --help before any "--".
bool asks_for_help(int argc, const char* const* argv);

/// CLI11 check of an argument that names an input file: it passes a regular file (or a link to
/// one) of at most kMaxInputFileBytes; otherwise it names the path and the true reason:
/// "PATH: file not found", "PATH: is a broken symbolic link", "PATH: is a FIFO (named pipe), not
/// a regular file" (also a directory, a character or block device, a socket), "PATH: cannot be
/// read: Permission denied", "PATH: is N bytes: larger than the limit ...". It only looks at the
/// path (stat), never opens it, so a FIFO cannot make it wait.
CLI::Validator input_file_check();

/// CLI11 check of an argument that is a bundled airframe's name or a file (trim, linearize): a
/// path that does not exist passes (a bundled name, or resolve_airframe's error at run time); one
/// that exists is checked as by input_file_check, since load_vehicle reads it as it is.
CLI::Validator airframe_check();

/// `text` safe to write to a terminal: every byte outside printable ASCII (0x20..0x7e) except
/// '\n' written as \xNN, each line cut after `max_line_chars` characters with "...". Backslashes
/// are kept, so that a message already escaped (with uavdyn::printable) is not escaped twice.
std::string printable_message(std::string_view text, std::size_t max_line_chars = 2000);

/// geo2ecef, ecef2geo, geo2ned, ned2geo (cmd_geo.cpp).
void register_geo_commands(CLI::App& app);

/// frames-demo: a short report on a scenario of examples/frames/demo.txt (cmd_frames_demo.cpp).
void register_frames_demo_command(CLI::App& app);

/// sim: flies a scenario file and writes its CSV log (cmd_sim.cpp).
void register_sim_command(CLI::App& app);
/// `mc`: a scenario's Monte Carlo ensemble (cmd_mc.cpp).
void register_mc_command(CLI::App& app);
/// trim: the steady flight of an airframe (cmd_trim.cpp).
void register_trim_command(CLI::App& app);
/// linearize: the linear models and modes at a trim (cmd_linearize.cpp).
void register_linearize_command(CLI::App& app);
/// qualities: the MIL-F-8785C flying-qualities levels at a trim (cmd_qualities.cpp).
void register_qualities_command(CLI::App& app);
/// performance: stall, minimum speeds, climb, glide and the trim sweep (cmd_performance.cpp).
void register_performance_command(CLI::App& app);
/// import avl|vspaero: a stability-derivative airframe from AVL or VSPAERO (cmd_import.cpp).
void register_import_command(CLI::App& app);
/// autopilot: the autopilot's gains designed at a trim (cmd_autopilot.cpp).
void register_autopilot_command(CLI::App& app);
void register_sitl_command(CLI::App& app);
/// verify: the reference checks that ship with uavdyn (cmd_verify.cpp).
void register_verify_command(CLI::App& app);

}  // namespace uavdyn::cli
