#pragma once
/// @file
/// The decoupled forms of an Euler-form linear model (docs/models.md, "Linearization"): the extra
/// states residualized, then a subset of states and inputs selected.

#include <string>
#include <vector>

#include "uavdyn/analysis/linearize.hpp"

namespace uavdyn::internal {

/// The rigid-body model of an Euler-form model with its extra states (index >= 12) held at their
/// quasi-steady values: from 0 = A21 dx + A22 dz + B2 du,
///   A_r = A11 - A12 A22^-1 A21,  B_r = B1 - A12 A22^-1 B2,
///   C_r = C1 - C2 A22^-1 A21,    D_r = D - C2 A22^-1 B2.
/// An extra state that drives nothing (its column of A, apart from its own diagonal, and of C is
/// zero: a discrete gust's penetration distance outside the gust) is left out first, which is
/// exact. When A22 of the rest is singular (an extra state with no quasi-steady value that still
/// drives something) the matrices are NaN. Throws ConfigError (naming `caller`) when the model is
/// not in the Euler form.
LinearModel residualize_extra_states(const LinearModel& euler_form, const std::string& caller);

/// The states `states` and inputs `inputs` of a residualized model, by name; the state "h_m" is
/// the state "down_m" with its sign flipped (its row and column of A, row of B and column of C).
/// Throws ConfigError (naming `caller`) for a missing input.
LinearModel select_states_and_inputs(const LinearModel& model, const std::vector<std::string>& states,
                                     const std::vector<std::string>& inputs, const std::string& caller);

}  // namespace uavdyn::internal
