#pragma once
/// @file
/// The state block of the continuous turbulence: the shaping filters' states, integrated with the
/// rigid body (docs/models.md, "Turbulence in the equations of motion").

#include <string>
#include <string_view>
#include <vector>

#include "uavdyn/env/turbulence_model.hpp"
#include "uavdyn/vocabulary/state_block.hpp"

namespace uavdyn {

/// The turbulence filters as a state block: TurbulenceModel::state_count() states
/// (TurbulenceModel::state_names()), driven by the step's white noise. The filters' coefficients are
/// those held over the step (StepInputs::coefficients_held) or else those of the evaluation's mean
/// airspeed and height above the terrain. The filters settle at rest (0, the mean of their
/// stationary distribution) and are steady in a trim without noise.
class TurbulenceBlock final : public StateBlock {
 public:
  /// @param model the filters (copied)
  /// @param terrain_height the height (m above the ellipsoid) from which the height above ground is measured
  TurbulenceBlock(const TurbulenceModel& model, double terrain_height)
      : model_(model), terrain_height_(terrain_height) {}

  std::string_view name() const override { return "turbulence"; }
  int state_count() const override { return model_.state_count(); }
  std::vector<std::string> state_names() const override { return model_.state_names(); }
  void calc_state_derivative(const FlightCondition& fc, const Controls& u, const StateVector& x,
                             const StepInputs& in, StateVector& xdot) const override;

  /// The filters' coefficients at the mean airspeed and height above ground of fc: those a step
  /// starting at fc holds (StepInputs::turbulence_coefficients).
  TurbulenceCoefficients calc_coefficients(const FlightCondition& fc) const {
    return model_.calc_coefficients(fc.mean_airspeed, fc.geo.h - terrain_height_);
  }
  /// The gust of the filter states of x (m/s and rad/s, in B).
  Gust calc_gust(const StateVector& x) const {
    return model_.calc_gust(x.data() + state_offset(), 0.0, 0.0);  // the output reads neither V nor h
  }

  /// The gust and, into xdot, the filters' rates in one pass (the derivative's form, in which the
  /// flight condition reads the gust; equal to calc_gust and calc_state_derivative). fc must hold
  /// the evaluation's mean airspeed and height (its gust is not read).
  Gust calc_gust_and_rates(const FlightCondition& fc, const StateVector& x, const StepInputs& in,
                           StateVector& xdot) const;

  const TurbulenceModel& model() const { return model_; }

 private:
  TurbulenceModel model_;
  double terrain_height_;
};

}  // namespace uavdyn
