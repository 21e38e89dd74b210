#include "uavdyn/dynamics/airspeed_lag_block.hpp"

#include <cmath>
#include <fmt/format.h>

#include "uavdyn/core/error.hpp"

namespace uavdyn {

AirspeedLagBlock::AirspeedLagBlock(double time_constant) : tau_(time_constant), inv_tau_(1.0 / time_constant) {
  if (!(std::isfinite(time_constant) && time_constant > 0.0)) {
    throw ConfigError(fmt::format("airspeed_lag.time_constant_s = {}: must be finite and > 0", time_constant));
  }
}

void AirspeedLagBlock::calc_state_derivative(const FlightCondition& fc, const Controls& u, const StateVector& x,
                                             const StepInputs& in, StateVector& xdot) const {
  (void)u, (void)in;
  xdot[state_offset()] = (fc.air.airspeed - x[state_offset()]) * inv_tau_;
}

void AirspeedLagBlock::settle_states(const FlightCondition& fc, const Controls& u, StateVector& x) const {
  (void)u;
  x[state_offset()] = fc.air.airspeed;
}

}  // namespace uavdyn
