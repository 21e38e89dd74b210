// libFuzzer target: the control table reader (io_detail::parse_control_table) and the timeline of the table.
// The work is in fuzz/entries (feed_control_table), shared with tests/unit/io/test_fuzz_regressions.cpp.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  uavdyn::fuzz::feed_control_table(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
