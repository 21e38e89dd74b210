#pragma once
/// @file
/// Everything the force models and the logs need that follows from the state and the environment:
/// position in every form, attitude relative to the local NED, the atmosphere, the wind triangle
/// and the gravity. Computed once per derivative evaluation by Model::calc_flight_condition.

#include "uavdyn/vocabulary/controls.hpp"
#include "uavdyn/env/atmosphere.hpp"
#include "uavdyn/env/gust.hpp"
#include "uavdyn/frames/geodetic.hpp"
#include "uavdyn/frames/wind_triangle.hpp"
#include "uavdyn/math/types.hpp"

namespace uavdyn {

/// Derived quantities at one time (SI units; frames in the names).
struct FlightCondition {
  double t = 0.0;                   ///< time (s)
  Geodetic geo;                     ///< geodetic position of Bo (rad, rad, m)
  Vec3 p_NoBo_N = Vec3::Zero();     ///< position from the scenario origin No, in N at No (m)
  Mat3 R_NB = Mat3::Identity();     ///< attitude of B relative to the local NED at Bo
  Mat3 R_XB = Mat3::Identity();     ///< attitude in the state's frame (N flat, E ellipsoidal)
  Vec3 v_B = Vec3::Zero();          ///< velocity relative to the Earth, in B (m/s)
  Vec3 v_NB_N = Vec3::Zero();       ///< ground velocity in the local NED (m/s)
  Vec3 w_IB_B = Vec3::Zero();       ///< body rates relative to inertial space (rad/s)
  Vec3 w_NB_B = Vec3::Zero();       ///< body rates relative to the local NED (rad/s)
  Vec3 w_AB_B = Vec3::Zero();       ///< body rates relative to the air mass, gust rates removed (rad/s)
  AtmosphereState atmosphere;       ///< air at h
  Vec3 v_NA_N = Vec3::Zero();       ///< mean wind, local NED (m/s)
  Gust gust;                        ///< turbulence: linear (m/s) and angular (rad/s) gusts in B
  double mean_airspeed = 0.0;       ///< airspeed relative to the mean wind, without the gust (m/s)
  Vec3 v_AB_B = Vec3::Zero();       ///< air-relative velocity, in B (m/s): v_B - R_BN v_NA_N - gust.v_B
  AirData air;                      ///< airspeed (m/s), alpha, beta (rad), with their sines and cosines
  double qbar = 0.0;                ///< dynamic pressure rho Va^2 / 2 (Pa)
  double mach = 0.0;                ///< Va / a (-)
  /// Gravity (flat Earth, in N) or gravitation (ellipsoidal Earth, in E) (m/s^2): the
  /// acceleration the equations of motion add.
  Vec3 gravity = Vec3::Zero();
  /// Effective control deflections seen by the force models (from the actuator states, or the
  /// limited commands when the airframe has no actuator dynamics).
  Deflections deflections;
  /// Magnitude of the local gravity (m/s^2): |g_N| (flat) or |G - w x (w x r)| (ellipsoidal).
  double local_gravity = 0.0;
};

}  // namespace uavdyn
