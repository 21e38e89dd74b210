// libFuzzer target: the scenario reader (load_scenario_from_string) and build_model.
// The work is in fuzz/entries (feed_scenario), shared with tests/unit/io/test_fuzz_regressions.cpp.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  uavdyn::fuzz::feed_scenario(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
