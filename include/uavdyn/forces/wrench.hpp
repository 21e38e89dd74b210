#pragma once
/// @file
/// A wrench: a force and a moment about a point, expressed in one frame.

#include "uavdyn/math/types.hpp"

namespace uavdyn {

/// Force F (N) and moment M (N m) about Bo, both expressed in B (CONVENTIONS: F_Bo_B).
struct Wrench {
  Vec3 F_B = Vec3::Zero();  ///< force (N, in B)
  Vec3 M_B = Vec3::Zero();  ///< moment about Bo (N m, in B)

  Wrench& operator+=(const Wrench& o) {
    F_B += o.F_B;
    M_B += o.M_B;
    return *this;
  }
};

/// Moves a wrench computed about a point P to Bo, in place: M_Bo = M_P + p_BoP_B x F (F
/// unchanged). P at Bo (an exact zero offset) leaves w as it is, so a force model returns its
/// wrench as computed, not re-read for a zero cross product.
/// @param w force and moment about P, in B; on return about Bo
/// @param p_BoP_B position of P from Bo, in B (m)
inline void shift_to_cg(Wrench& w, const Vec3& p_BoP_B) {
  if (!(p_BoP_B.array() == 0.0).all()) {
    w.M_B += p_BoP_B.cross(w.F_B);
  }
}

}  // namespace uavdyn
