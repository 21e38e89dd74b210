#pragma once
// Registration of the CLI subcommands. Each subcommand file adds its CLI11 subcommand and the
// action to run when it is selected; main() parses and then runs the selected action.
#include <CLI/CLI.hpp>
#include <functional>

namespace uavdyn::cli {

/// What a subcommand does once parsed; returns the process exit status (0 ok, 1 runtime error).
using Action = std::function<int()>;

/// Attaches `action` to the subcommand `sub`.
void set_action(const CLI::App* sub, Action action);

/// Runs the action of the subcommand that was parsed.
int run_selected(const CLI::App& app);

/// geo2ecef, ecef2geo, geo2ned, ned2geo (cmd_geo.cpp).
void register_geo_commands(CLI::App& app);

/// frames-demo: a short report on a scenario of examples/frames/demo.txt (cmd_frames_demo.cpp).
void register_frames_demo_command(CLI::App& app);

/// sim: flies a scenario file and writes its CSV log (cmd_sim.cpp).
void register_sim_command(CLI::App& app);
/// trim: the steady flight of an airframe (cmd_trim.cpp).
void register_trim_command(CLI::App& app);
/// linearize: the linear models and modes at a trim (cmd_linearize.cpp).
void register_linearize_command(CLI::App& app);

}  // namespace uavdyn::cli
