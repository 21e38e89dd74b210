#pragma once
/// @file
/// Finding a compiled model's variables by the names a user or the S-119 standard gives them, for
/// the parts that bind a DAVE-ML model to uavdyn (forces/daveml_forces.hpp, loop/daveml_controller.hpp).
/// Done once, when a binding is made; never per evaluation.

#include <string>
#include <string_view>

#include "uavdyn/daveml/program.hpp"
#include "uavdyn/daveml/units.hpp"

namespace uavdyn::daveml {

/// Whether two S-119 standard names are the same, letter case aside (F16_prop.dml writes
/// `altitudeMSL` for the standard `altitudeMsl`).
bool same_standard_name(std::string_view a, std::string_view b);

/// The slot of the variable `what` (its varID, else its name) in `program`. Throws ConfigError
/// "<prefix> '<what>': the model <file> has no such variable (varID or name)", with a did-you-mean.
int find_variable(const Program& program, const std::string& what, const std::string& prefix);

/// The SI conversion of variable `v`'s units. Throws ConfigError "<prefix>: variable '<id>'
/// (<name>): <why>" for a unit that units.hpp does not know.
SiConversion si_conversion_of(const VariableInfo& v, const std::string& prefix);

}  // namespace uavdyn::daveml
