#include <string>

#include "uavdyn/dynamics/gust_block.hpp"
#include "uavdyn/dynamics/turbulence_block.hpp"

namespace uavdyn {

void TurbulenceBlock::calc_state_derivative(const FlightCondition& fc, const Controls& u, const StateVector& x,
                                            const StepInputs& in, StateVector& xdot) const {
  (void)u;
  calc_gust_and_rates(fc, x, in, xdot);
}

Gust TurbulenceBlock::calc_gust_and_rates(const FlightCondition& fc, const StateVector& x, const StepInputs& in,
                                          StateVector& xdot) const {
  // Shaped with the mean airspeed, never with one that already contains the gust.
  const double* x_turb = x.data() + state_offset();
  double* xdot_turb = xdot.data() + state_offset();
  if (in.coefficients_held) {
    return model_.calc_gust_and_state_derivative(x_turb, in.turbulence_noise, in.turbulence_coefficients, xdot_turb);
  }
  return model_.calc_gust_and_state_derivative(x_turb, in.turbulence_noise, calc_coefficients(fc), xdot_turb);
}

std::vector<std::string> GustBlock::state_names() const {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < gusts_.size(); ++i) {
    names.push_back("gust" + std::to_string(i) + "_x_m");  // DiscreteGustModel's gust_x_m, numbered
  }
  return names;
}

void GustBlock::calc_state_derivative(const FlightCondition& fc, const Controls& u, const StateVector& x,
                                      const StepInputs& in, StateVector& xdot) const {
  (void)u, (void)x, (void)in;
  // Penetration distances: flown through the air mass at the mean airspeed (no gust in it).
  for (std::size_t i = 0; i < gusts_.size(); ++i) {
    xdot[state_offset() + static_cast<int>(i)] = gusts_[i].calc_state_derivative(fc.t, fc.mean_airspeed);
  }
}

}  // namespace uavdyn
