#pragma once
/// @file
/// The registry of component kinds (src/io/component_kinds.cpp): one entry per kind with its
/// section, its model key, its reader and its factory, and the readers of the registered kinds
/// (defined in the loader of their section, src/io/aero_loader.cpp and propulsion_loader.cpp).

#include <string>
#include <string_view>

#include "io/internal/yaml_reader.hpp"
#include "uavdyn/forces/beard_mclain_aero.hpp"
#include "uavdyn/forces/constant_aero.hpp"
#include "uavdyn/forces/daveml_forces.hpp"
#include "uavdyn/forces/landing_gear.hpp"
#include "uavdyn/forces/propulsion.hpp"
#include "uavdyn/forces/table_aero.hpp"
#include "uavdyn/io/component_config.hpp"

namespace uavdyn::io_detail {

/// One registered kind of component.
struct ComponentKind {
  std::string_view section;  ///< "aerodynamics" or "propulsion"
  std::string_view model;    ///< the `model:` key of the section
  /// Reads the section's mapping (its keys already checked against the section's) into a
  /// ComponentConfig of this kind: the kind's reader, then its factory attached.
  ComponentConfig (*read)(const ComponentKind& kind, const MapReader& section);
};

/// The reader of a kind: its params reader `Read` (P Read(const MapReader&)), whose result is
/// held with the factory make_component<C, P>.
template <class C, auto Read>
ComponentConfig read_component(const ComponentKind& kind, const MapReader& section) {
  using P = decltype(Read(section));
  return ComponentConfig(std::string(kind.section), std::string(kind.model), Read(section), &make_component<C, P>);
}

/// A registry line: component class C, made from what `Read` returns, under `section` and `model`.
template <class C, auto Read>
constexpr ComponentKind kind(std::string_view section, std::string_view model) {
  return ComponentKind{section, model, &read_component<C, Read>};
}

/// The kind that the `model:` value names within `section`; otherwise fails at the value,
/// "<file>:<line>: <path>.model = <value>: must be one of <the keys registered under section>".
const ComponentKind& choose_component_kind(std::string_view section, const Value& model);

// The readers of the registered kinds. Each takes the section's MapReader, refuses the keys of
// the other models of its section ("applies only to model ..."), and returns validated params.

ConstantAeroParams read_constant(const MapReader& aerodynamics);         ///< src/io/aero_loader.cpp
BeardMcLainAeroParams read_beard_mclain(const MapReader& aerodynamics);  ///< src/io/aero_loader.cpp
TableAeroParams read_table_aero(const MapReader& aerodynamics);          ///< src/io/aero_loader.cpp
SimplePropellerParams read_simple(const MapReader& unit);                ///< src/io/propulsion_loader.cpp
MotorPropellerParams read_motor_propeller(const MapReader& unit);        ///< src/io/propulsion_loader.cpp
LandingGearParams read_spring_damper(const MapReader& landing_gear);     ///< src/io/landing_gear_loader.cpp
DavemlForcesParams read_daveml_aero(const MapReader& aerodynamics);     ///< src/io/daveml_forces_loader.cpp
DavemlForcesParams read_daveml_propulsion(const MapReader& unit);        ///< src/io/daveml_forces_loader.cpp

/// Keys of the DAVE-ML models, refused by the other models of their sections.
inline constexpr std::string_view kDavemlKeys[] = {"file", "inputs", "outputs"};

}  // namespace uavdyn::io_detail
