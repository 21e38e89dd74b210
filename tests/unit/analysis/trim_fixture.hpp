#pragma once
// The models the trim tests fly: bundled airframes in Beard & McLain's constant air and gravity.
#include <string>

#include "uavdyn/assembly/build_model.hpp"
#include "uavdyn/io/flight_setup.hpp"

namespace test {

inline constexpr double kBookDensity = 1.2682;  // kg/m^3, Beard & McLain
inline constexpr double kBookGravity = 9.81;    // m/s^2

inline uavdyn::FlightSetup book_setup() {
  uavdyn::FlightSetup s;
  s.density = kBookDensity;
  s.gravity = kBookGravity;
  return s;
}

inline uavdyn::Model book_model(const std::string& airframe, const uavdyn::FlightSetup& setup = book_setup()) {
  return uavdyn::build_model(uavdyn::load_vehicle(airframe), setup);
}

}  // namespace test
