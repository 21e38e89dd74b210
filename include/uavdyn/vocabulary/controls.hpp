#pragma once
/// @file
/// Pilot or autopilot commands to the vehicle: a value type.

namespace uavdyn {

/// Control commands. Deflections in rad (trailing edge down positive for elevator and flaps,
/// Beard & McLain's sign conventions for aileron and rudder); throttle 0..1.
struct Controls {
  double elevator = 0.0;  ///< (rad)
  double aileron = 0.0;   ///< (rad)
  double rudder = 0.0;    ///< (rad)
  double throttle = 0.0;  ///< (0..1)
  double flaps = 0.0;     ///< (rad)
};

/// Effective deflections that the force models see: the actuator outputs after the mixer, turned
/// back into elevator, aileron and rudder equivalents (see control_system.hpp for the mixers), and
/// the throttle after its own lag. Without actuator dynamics
/// they equal the commands, limited. Same units and signs as Controls.
struct Deflections {
  double elevator = 0.0;  ///< (rad)
  double aileron = 0.0;   ///< (rad)
  double rudder = 0.0;    ///< (rad)
  double throttle = 0.0;  ///< (0..1)
  double flaps = 0.0;     ///< (rad)
};

}  // namespace uavdyn
