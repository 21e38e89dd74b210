#pragma once
/// @file
/// The numeric state vector of a simulation: a column vector whose length is fixed per model at
/// run time, with storage on the stack (at most kMaxStates entries), so that the derivative
/// function and the integrators never allocate on the heap.

#include <Eigen/Core>

namespace uavdyn {

/// Upper bound on the number of states of any model: 13 rigid-body states plus room for actuators,
/// rotor speeds and turbulence filters.
inline constexpr int kMaxStates = 48;

/// State vector with run-time length <= kMaxStates and inline storage (no heap).
using StateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStates, 1>;

}  // namespace uavdyn
