#pragma once
/// @file
/// Text from a user's input quoted in a message, made safe to print: control characters and bytes
/// outside printable ASCII are written as \xNN (so a binary file's bytes never reach a terminal
/// raw), and a long text is cut with "..." after `max_chars` characters.

#include <cstddef>
#include <string>
#include <string_view>

namespace uavdyn {

/// `text` with every byte outside 0x20..0x7e written as \xNN (a backslash as \\), cut to
/// `max_chars` characters of output followed by "..." when longer.
std::string printable(std::string_view text, std::size_t max_chars = 80);

}  // namespace uavdyn
