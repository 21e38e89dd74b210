#pragma once
// The flight condition of a set of trim variables, shared by the solver and its diagnosis.
#include <array>

#include "uavdyn/analysis/trim.hpp"
#include "uavdyn/vocabulary/controls.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/math/types.hpp"

namespace uavdyn::internal {

using TrimValues = std::array<double, kTrimVariableCount>;

/// The state of the trim variables v with what the residual needs besides it.
struct TrimPoint {
  StateVector state;
  Controls controls;
  Vec3 v_AB_B = Vec3::Zero();  ///< air-relative velocity (m/s, in B)
  Vec3 w_NB_B = Vec3::Zero();  ///< the turn's body rates relative to NED (rad/s)
  double pitch = 0.0;          ///< theta (rad)
  bool geometry_ok = true;     ///< false when no pitch gives the flight-path angle
};

TrimPoint make_trim_point(const Model& model, const TrimSpec& spec, const TrimValues& v);
Controls trim_controls(const TrimValues& v);
/// The deflection of a control variable (elevator, aileron, rudder, throttle or flaps).
double deflection_of(const Deflections& d, TrimVariable control);

}  // namespace uavdyn::internal
