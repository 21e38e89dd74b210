#pragma once
/// @file
/// "Did you mean ...?" for a misspelt name (a command, an option, a key): the closest of the
/// allowed names. The same rule as the configuration loaders' (src/io/internal/suggest.hpp), made
/// public for the command-line tool, so that every "did you mean" of uavdyn agrees.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace uavdyn {

/// The candidate closest to `name`, if one is close enough to be a plausible misspelling: one
/// that differs only in letter case, else the one with the smallest Levenshtein distance when
/// that distance is at most max(1, |name| / 3) (ties: the first in `candidates`); nothing else.
std::optional<std::string> find_closest_name(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace uavdyn
