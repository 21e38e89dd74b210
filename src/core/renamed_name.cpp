// The table of renamed quantities (one spelling of each).
#include "uavdyn/core/renamed_name.hpp"

#include <algorithm>
#include <array>
#include <utility>

namespace uavdyn {

namespace {

/// Old first word -> new first word.
constexpr std::array<std::pair<std::string_view, std::string_view>, 5> kRenamedWords{{
    {"altitude", "h"},
    {"heading", "yaw"},
    {"phi", "roll"},
    {"theta", "pitch"},
    {"psi", "yaw"},
}};

}  // namespace

std::optional<std::string> find_renamed_name(std::string_view name, const std::vector<std::string>& candidates) {
  const std::size_t start = name.find_first_not_of('-');
  if (start == std::string_view::npos) {
    return std::nullopt;
  }
  const std::size_t end = std::min(name.find_first_of("_-", start), name.size());
  const std::string_view word = name.substr(start, end - start);
  for (const auto& [old_word, new_word] : kRenamedWords) {
    if (word == old_word) {
      std::string renamed = std::string(name.substr(0, start)) + std::string(new_word) + std::string(name.substr(end));
      if (std::find(candidates.begin(), candidates.end(), renamed) != candidates.end()) {
        return renamed;
      }
    }
  }
  return std::nullopt;
}

std::string renamed_hint(std::string_view name, const std::vector<std::string>& candidates) {
  const std::optional<std::string> renamed = find_renamed_name(name, candidates);
  return renamed ? " (renamed: use '" + *renamed + "')" : std::string();
}

}  // namespace uavdyn
