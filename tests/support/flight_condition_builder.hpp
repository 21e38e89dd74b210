#pragma once
// A FlightCondition built by hand for force-model tests (header-only; tests/support is on every
// test program's include path).
#include <cmath>

#include "uavdyn/vocabulary/flight_condition.hpp"

namespace uavdyn::test {

/// Airspeed (m/s), alpha, beta (rad) with their sines and cosines, body rates relative to the air
/// (rad/s), effective deflections (rad) and throttle, qbar from the density rho (kg/m^3).
inline FlightCondition make_flight_condition(double Va, double alpha, double beta, const Vec3& w_AB_B, double de,
                                             double da, double dr, double throttle = 0.0, double rho = 1.2682) {
  FlightCondition fc;
  fc.air.airspeed = Va;
  fc.air.alpha = alpha;
  fc.air.beta = beta;
  fc.air.cos_alpha = std::cos(alpha);
  fc.air.sin_alpha = std::sin(alpha);
  fc.air.cos_beta = std::cos(beta);
  fc.air.sin_beta = std::sin(beta);
  fc.atmosphere.density = rho;
  fc.qbar = 0.5 * rho * Va * Va;
  fc.w_AB_B = w_AB_B;
  fc.deflections.elevator = de;
  fc.deflections.aileron = da;
  fc.deflections.rudder = dr;
  fc.deflections.throttle = throttle;
  return fc;
}

}  // namespace uavdyn::test
