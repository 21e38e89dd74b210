// The `output` section: the log file, whether to log each component's force and moment, and the
// output rate (its number is read with the simulation settings).

#include "io/internal/sections.hpp"

namespace uavdyn::io_detail {

OutputSection read_output(const std::optional<Value>& output) {
  OutputSection out;
  if (!output) {
    return out;
  }
  const MapReader r(*output, {"file", "rate_hz", "component_forces"});
  if (const auto file = r.find("file")) {
    out.file = file->string();
  }
  out.component_forces = r.boolean_or("component_forces", false);
  out.rate_hz = r.find("rate_hz");
  return out;
}

}  // namespace uavdyn::io_detail
