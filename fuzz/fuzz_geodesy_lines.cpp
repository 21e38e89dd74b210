// libFuzzer target: the geodesy line filters of the CLI (apps/uavdyn/line_reader.hpp).
// The work is in fuzz/entries (feed_geodesy_lines), shared with tests/unit/io/test_fuzz_regressions.cpp.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  uavdyn::fuzz::feed_geodesy_lines(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
