#pragma once
// The message of the ConfigError that f throws, or "(no ConfigError)" (header-only; tests/support is
// on every test program's include path).
#include <string>
#include <utility>

#include "uavdyn/core/error.hpp"

namespace uavdyn::test {

template <class F>
std::string config_error_of(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no ConfigError)";
}

}  // namespace uavdyn::test
