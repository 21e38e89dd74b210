// The registry of component kinds: one line per kind (section, model key, class, reader). A new
// kind adds its reader to its section's loader, declares it in io/internal/component_kinds.hpp and
// adds its line here; the loaders' `model:` choice, ComponentConfig and build_model follow.

#include "io/internal/component_kinds.hpp"

#include <string>
#include <string_view>
#include <vector>

#include "uavdyn/io/component_kinds.hpp"

namespace uavdyn::io_detail {

namespace {

// The order is the order of the "must be one of ..." messages.
constexpr ComponentKind kKinds[] = {
    kind<ConstantAero, read_constant>("aerodynamics", "constant"),
    kind<BeardMcLainAero, read_beard_mclain>("aerodynamics", "beard_mclain"),
    kind<TableAero, read_table_aero>("aerodynamics", "table"),
    kind<DavemlForces, read_daveml_aero>("aerodynamics", "daveml"),
    kind<SimplePropeller, read_simple>("propulsion", "simple"),
    kind<MotorPropeller, read_motor_propeller>("propulsion", "motor_propeller"),
    kind<DavemlForces, read_daveml_propulsion>("propulsion", "daveml"),
    kind<LandingGear, read_spring_damper>("landing_gear", "spring_damper"),
};

}  // namespace

const ComponentKind& choose_component_kind(std::string_view section, const Value& model) {
  const std::string word = model.string();
  std::string list;
  for (const ComponentKind& k : kKinds) {
    if (k.section != section) {
      continue;
    }
    if (word == k.model) {
      return k;
    }
    list += list.empty() ? "" : ", ";
    list += k.model;
  }
  model.fail(fmt::format("must be one of {}", list));
}

}  // namespace uavdyn::io_detail

namespace uavdyn {

std::vector<ComponentKindKey> component_kinds() {
  std::vector<ComponentKindKey> out;
  for (const io_detail::ComponentKind& k : io_detail::kKinds) {
    out.push_back({k.section, k.model});
  }
  return out;
}

std::vector<std::string_view> component_models(std::string_view section) {
  std::vector<std::string_view> out;
  for (const io_detail::ComponentKind& k : io_detail::kKinds) {
    if (k.section == section) {
      out.push_back(k.model);
    }
  }
  return out;
}

}  // namespace uavdyn
