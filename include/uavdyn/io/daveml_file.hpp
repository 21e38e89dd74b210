#pragma once
/// @file
/// Loading a DAVE-ML 2.0 file (ANSI/AIAA S-119) from disk: read safely (io/input_file.hpp: a
/// regular file only, size-limited), parsed (daveml/parse.hpp) and compiled (daveml/program.hpp).

#include <string>

#include "uavdyn/daveml/model.hpp"

namespace uavdyn {

/// Reads, parses and compiles the DAVE-ML file `path`.
/// Throws ConfigError: read_input_file's "<path>: <reason>" (missing, a directory, a device, too
/// large), then parse_document's and Program::compile's "<path>:<line>: ..." messages.
DavemlModel load_daveml(const std::string& path);

}  // namespace uavdyn
