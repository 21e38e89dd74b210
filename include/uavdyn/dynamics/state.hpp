#pragma once
/// @file
/// The documented layout of the simulation state vector, shared by the equations of motion, the
/// logs, linearization and Python.
///
/// | index | flat Earth            | ellipsoidal Earth       | unit  |
/// |-------|-----------------------|-------------------------|-------|
/// | 0..2  | p_NoBo_N (N, E, D)    | p_EoBo_E (ECEF x, y, z) | m     |
/// | 3..5  | v_NB_B (u, v, w)      | v_EB_B (u, v, w)        | m/s   |
/// | 6..9  | q_NB (qw, qx, qy, qz) | q_EB (qw, qx, qy, qz)   | -     |
/// | 10..12| w_NB_B (p, q, r)      | w_IB_B (p, q, r)        | rad/s |
/// | 13..  | extra states declared by components (actuators, rotor speeds, filters)  | |
///
/// Velocity is relative to the Earth and expressed in B; body rates are relative to inertial space
/// (for the flat Earth N is inertial, so w_NB_B = w_IB_B).

#include <string>
#include <vector>

#include "uavdyn/dynamics/earth_model.hpp"
#include "uavdyn/vocabulary/state_vector.hpp"
#include "uavdyn/math/types.hpp"

namespace uavdyn {

/// Offsets of the rigid-body blocks in the state vector.
struct StateIndex {
  static constexpr int kPosition = 0;
  static constexpr int kVelocity = 3;
  static constexpr int kQuaternion = 6;
  static constexpr int kRates = 10;
  static constexpr int kRigidBodyCount = 13;
};

/// The rigid-body part of the state, unpacked (see the table above for the frames).
struct RigidBodyState {
  Vec3 position = Vec3::Zero();  ///< p_NoBo_N (flat) or p_EoBo_E (ellipsoidal) (m)
  Vec3 v_B = Vec3::Zero();       ///< velocity relative to the Earth, in B (m/s)
  Quat q = Quat::Identity();     ///< q_NB (flat) or q_EB (ellipsoidal)
  Vec3 w_IB_B = Vec3::Zero();    ///< inertial body rates, in B (rad/s)
};

/// Reads the rigid-body blocks of a state vector.
RigidBodyState unpack_rigid_body(const StateVector& x);
/// Writes the rigid-body blocks into x (which must have at least 13 entries).
void pack_rigid_body(const RigidBodyState& s, StateVector& x);

/// Normalizes the attitude quaternion block of x in place (q <- q / |q|); the rule applied by the
/// simulator after every accepted integration step.
void normalize_attitude(StateVector& x);

/// Names of the 13 rigid-body states for the Earth kind, with units, e.g. "north_m", "u_mps",
/// "qw", "p_radps"; extra states append their own names.
std::vector<std::string> rigid_body_state_names(EarthKind kind);

}  // namespace uavdyn
