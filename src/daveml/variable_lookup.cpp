#include "uavdyn/daveml/variable_lookup.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <vector>

#include "uavdyn/core/closest_name.hpp"
#include "uavdyn/core/error.hpp"

namespace uavdyn::daveml {

bool same_standard_name(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

int find_variable(const Program& program, const std::string& what, const std::string& prefix) {
  if (const auto slot = program.find(what)) {
    return *slot;
  }
  std::vector<std::string> candidates;
  for (int i = 0; i < program.variable_count(); ++i) {
    candidates.push_back(program.variable(i).id);
    candidates.push_back(program.variable(i).name);
  }
  const auto guess = find_closest_name(what, candidates);
  throw ConfigError(fmt::format("{} '{}': the model {} has no such variable (varID or name){}", prefix, what,
                                program.file(), guess ? fmt::format(" (did you mean '{}'?)", *guess) : ""));
}

SiConversion si_conversion_of(const VariableInfo& v, const std::string& prefix) {
  try {
    return si_conversion(v.units);
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: variable '{}' ({}): {}", prefix, v.id, v.name, e.what()));
  }
}

}  // namespace uavdyn::daveml
