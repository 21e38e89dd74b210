#pragma once
/// @file
/// What the turbulence filters' state derivative needs of the mean airspeed and the height: the
/// coefficients that a fixed-step simulation holds over a step with the noise (StepInputs).

#include <array>

namespace uavdyn {

/// Largest number of turbulence filter states of any form (von Karman: 11).
inline constexpr int kTurbulenceMaxStateCount = 11;

/// The filters' coefficients at one mean airspeed and height: what the state derivative needs
/// of (V_mean, h), so that a fixed-step simulation can hold them over a step with the noise.
struct TurbulenceCoefficients {
  std::array<double, kTurbulenceMaxStateCount> rate{};  ///< 1 / (tau_i T) of each cascade state; 1/tau of p, q, r (1/s)
  std::array<double, 3> input_gain{};         ///< sigma sqrt(k T) of u, v, w (m/s per unit noise, sqrt(s))
  double gain_p = 0.0;                        ///< H_p gain (rad/s per unit noise, sqrt(s))
};

}  // namespace uavdyn
