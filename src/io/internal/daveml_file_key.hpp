#pragma once
// The `file` key of a DAVE-ML model in a YAML file (an aerodynamics section, a propulsion unit,
// `mass_daveml`, a scenario's `controller`): the name resolved against the folder of that YAML
// file, then read and compiled (uavdyn/io/daveml_file.hpp).

#include <memory>
#include <string>

#include "io/internal/yaml_reader.hpp"
#include "uavdyn/daveml/model.hpp"

namespace uavdyn::io_detail {

/// The model named by `file` (absolute, or relative to the folder of file.file()); its resolved
/// path in `*path` when given. Fails at the key's line: an empty name ("must name a DAVE-ML
/// file"), then load_daveml's messages (missing, not a regular file, too large, parse and compile).
std::shared_ptr<const DavemlModel> read_daveml_file(const Value& file, std::string* path = nullptr);

}  // namespace uavdyn::io_detail
