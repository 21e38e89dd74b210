#pragma once
/// @file
/// The registered component kinds: for each, the section of a vehicle file it belongs to
/// (`aerodynamics` or `propulsion`) and its model key there. The registration itself, one line
/// per kind with its reader and its factory, is the table of src/io/component_kinds.cpp; the
/// loaders' `model:` choice ("must be one of ...") is made from it, and ComponentConfig
/// (uavdyn/io/component_config.hpp) carries what a kind's reader made.

#include <string_view>
#include <vector>

namespace uavdyn {

/// The name of a registered component kind.
struct ComponentKindKey {
  std::string_view section;  ///< "aerodynamics" or "propulsion"
  std::string_view model;    ///< the `model:` key of that section, e.g. "beard_mclain"
};

/// Every registered kind, in the order of the table (which is the order the messages list them).
std::vector<ComponentKindKey> component_kinds();

/// The model keys registered under `section`, in the order of the table (empty for an unknown
/// section).
std::vector<std::string_view> component_models(std::string_view section);

}  // namespace uavdyn
