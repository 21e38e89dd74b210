// libFuzzer target: the airframe reader (load_vehicle_from_string), every aerodynamics and propulsion kind, and
// build_model. The work is in fuzz/entries (feed_airframe), shared with tests/unit/io/test_fuzz_regressions.cpp.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  uavdyn::fuzz::feed_airframe(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
