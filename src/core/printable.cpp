#include "uavdyn/core/printable.hpp"

#include <fmt/format.h>

namespace uavdyn {

std::string printable(std::string_view text, std::size_t max_chars) {
  std::string out;
  out.reserve(std::min(text.size(), max_chars) + 3);
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    const std::string piece = byte == '\\'                  ? std::string("\\\\")
                              : byte >= 0x20 && byte < 0x7f ? std::string(1, c)
                                                            : fmt::format("\\x{:02x}", byte);
    if (out.size() + piece.size() > max_chars) {
      out += "...";
      return out;
    }
    out += piece;
  }
  return out;
}

}  // namespace uavdyn
