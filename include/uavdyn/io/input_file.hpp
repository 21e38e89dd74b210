#pragma once
/// @file
/// Reading an input file whole, safely: only a regular file (or a link to one) is read, never a
/// device, a FIFO, a socket or a directory, and never more than a size limit, so that a path such
/// as /dev/zero or a named pipe fails at once with its reason instead of reading until memory
/// runs out. Every reader of uavdyn (scenarios, airframes, control tables, CSV logs, the CLI's
/// input files) reads through it.

#include <cstdint>
#include <optional>
#include <string>

#include "uavdyn/core/limits.hpp"

namespace uavdyn {

/// Reads the whole regular file `path`.
/// @param path the file
/// @param max_bytes the largest size accepted (bytes)
/// Throws ConfigError "<path>: <reason>" (the path's control bytes escaped): "file not found",
/// "is a broken symbolic link (...)", "is a directory, not a regular file",
/// "is a character device, not a regular file" (also block device, FIFO, socket), "cannot be read:
/// <strerror>" (permissions), or "is N bytes: larger than the limit of M bytes (...)". The check
/// of the size is repeated while reading, so a file that grows past the limit fails too.
std::string read_input_file(const std::string& path, std::uintmax_t max_bytes = kMaxInputFileBytes);

/// Why `path` cannot be read as an input file, found with stat alone (nothing is opened, so a FIFO
/// cannot block): read_input_file's reasons, without the path; nothing when it looks readable.
/// For command lines that check their file arguments before any work.
std::optional<std::string> check_input_file(const std::string& path, std::uintmax_t max_bytes = kMaxInputFileBytes);

/// The kind of a path that exists but is not a regular file ("a directory", "a character device",
/// "a block device", "a FIFO (named pipe)", "a socket", "not a regular file"), or "" for a regular
/// file or a path that does not exist. For messages of readers that open files themselves.
std::string describe_non_regular(const std::string& path);

}  // namespace uavdyn
