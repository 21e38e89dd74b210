#pragma once
/// @file
/// A first-order lag of the airspeed, as a pitot-static airspeed indicator shows it: the smallest
/// complete state block (one state with its name and unit, its rate, its steady value and its log
/// column), and the pattern for the sensors' states to come.

#include <string>
#include <string_view>
#include <vector>

#include "uavdyn/vocabulary/state_block.hpp"

namespace uavdyn {

/// Indicated airspeed V_i (m/s) as a first-order lag of the true airspeed Va of the flight
/// condition:  dV_i/dt = (Va - V_i) / tau.  One state, "airspeed_lag_mps"; steady in a trim
/// (V_i = Va there), and settled at Va. Time constant tau > 0 (s), e.g. 0.05 to 0.5 s for a
/// pneumatic line.
class AirspeedLagBlock final : public StateBlock {
 public:
  /// Throws ConfigError "airspeed_lag.time_constant_s = <v>: must be finite and > 0".
  explicit AirspeedLagBlock(double time_constant);

  std::string_view name() const override { return "airspeed_lag"; }
  int state_count() const override { return 1; }
  std::vector<std::string> state_names() const override { return {"airspeed_lag_mps"}; }
  void calc_state_derivative(const FlightCondition& fc, const Controls& u, const StateVector& x,
                             const StepInputs& in, StateVector& xdot) const override;
  void settle_states(const FlightCondition& fc, const Controls& u, StateVector& x) const override;

  double time_constant() const { return tau_; }

 private:
  double tau_;
  double inv_tau_;
};

}  // namespace uavdyn
