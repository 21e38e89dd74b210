#include "uavdyn/core/closest_name.hpp"

#include "io/internal/suggest.hpp"

namespace uavdyn {

std::optional<std::string> find_closest_name(std::string_view name, const std::vector<std::string>& candidates) {
  return io_detail::find_closest_key(name, candidates);
}

}  // namespace uavdyn
