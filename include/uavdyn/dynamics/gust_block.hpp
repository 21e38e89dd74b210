#pragma once
/// @file
/// The state block of the discrete gusts: one penetration distance per gust.

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "uavdyn/env/discrete_gust.hpp"
#include "uavdyn/vocabulary/state_block.hpp"

namespace uavdyn {

/// The discrete gusts as a state block: gust i's penetration distance "gust<i>_x_m" (m) at
/// state_offset() + i, flown through the air mass at the mean airspeed from the gust's start time
/// (DiscreteGustModel::calc_state_derivative). The distances grow in a steady flight
/// (TrimRule::drifting): the trim sets no condition on them.
class GustBlock final : public StateBlock {
 public:
  explicit GustBlock(std::vector<DiscreteGustModel> gusts) : gusts_(std::move(gusts)) {}

  std::string_view name() const override { return "gusts"; }
  int state_count() const override { return static_cast<int>(gusts_.size()); }
  std::vector<std::string> state_names() const override;
  void calc_state_derivative(const FlightCondition& fc, const Controls& u, const StateVector& x,
                             const StepInputs& in, StateVector& xdot) const override;
  TrimRule trim_rule() const override { return TrimRule::drifting; }

  std::size_t size() const { return gusts_.size(); }
  /// Gust velocity of gust i at its penetration distance in x (m/s, in B).
  Vec3 calc_gust_B(std::size_t i, const StateVector& x) const {
    return gusts_[i].calc_gust_B(x[state_offset() + static_cast<int>(i)]);
  }

 private:
  std::vector<DiscreteGustModel> gusts_;
};

}  // namespace uavdyn
