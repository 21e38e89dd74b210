#pragma once
/// @file
/// What one fixed integration step holds constant beside the controls: the turbulence's white
/// noise and the shaping filters' coefficients of the step's start. An explicit input of
/// Model::calc_derivative, set by the stepping core (sim/step_core.hpp) before each step; the
/// default (no noise, no held coefficients) is the input of trim and linearization.

#include <array>

#include "uavdyn/env/turbulence_coefficients.hpp"

namespace uavdyn {

/// Inputs held over one step beside the controls (docs/models.md, "Turbulence in the equations of
/// motion"). A value type: the stepping core writes a new one per step, the derivative only reads it.
struct StepInputs {
  /// The turbulence's unit-intensity white noise (samples of variance 1/h over a step of length h,
  /// TurbulenceNoise::draw); ignored without turbulence. Zero: no excitation, the filters decay.
  std::array<double, 6> turbulence_noise{};
  /// The filters' coefficients of the step's start (its mean airspeed and height above ground),
  /// held over the step as a discrete-time turbulence model holds them over a frame; used when
  /// `coefficients_held`. Otherwise each evaluation uses those of its own flight condition.
  TurbulenceCoefficients turbulence_coefficients{};
  bool coefficients_held = false;
};

}  // namespace uavdyn
