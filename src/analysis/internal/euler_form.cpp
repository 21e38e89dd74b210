#include "analysis/internal/euler_form.hpp"

#include "uavdyn/dynamics/state.hpp"
#include "uavdyn/frames/geodetic.hpp"
#include "uavdyn/frames/ned.hpp"
#include "uavdyn/math/euler.hpp"
#include "uavdyn/math/kinematics.hpp"
#include "uavdyn/math/quaternion.hpp"

namespace uavdyn::internal {
namespace {

constexpr int kExtraOffsetModel = StateIndex::kRigidBodyCount;  // 13
constexpr int kExtraOffsetEuler = EulerIndex::kRigidBodyCount;  // 12

bool is_flat(const Model& model) { return model.environment().earth.kind == EarthKind::flat; }

}  // namespace

std::vector<std::string> euler_rigid_body_state_names() {
  return {"north_m",  "east_m",    "down_m",  "u_mps",   "v_mps",   "w_mps",
          "roll_rad", "pitch_rad", "yaw_rad", "p_radps", "q_radps", "r_radps"};
}

std::vector<std::string> euler_state_names(const Model& model) {
  std::vector<std::string> names = euler_rigid_body_state_names();
  const std::vector<std::string> all = model.state_names();
  names.insert(names.end(), all.begin() + kExtraOffsetModel, all.end());
  return names;
}

Eigen::VectorXd to_euler_form(const Model& model, const StateVector& x) {
  const FlightCondition fc = model.calc_flight_condition(0.0, x, FlightConditionDetail::full);
  const EulerAngles e = calc_euler_from_R_NB(fc.R_NB);
  const Eigen::Index extras = x.size() - kExtraOffsetModel;
  Eigen::VectorXd y(kExtraOffsetEuler + extras);
  y.segment<3>(EulerIndex::kPosition) = fc.p_NoBo_N;
  y.segment<3>(EulerIndex::kVelocity) = x.segment<3>(StateIndex::kVelocity);
  y.segment<3>(EulerIndex::kAngles) = Vec3(e.roll, e.pitch, e.yaw);
  y.segment<3>(EulerIndex::kRates) = x.segment<3>(StateIndex::kRates);
  y.tail(extras) = x.tail(extras);
  return y;
}

StateVector from_euler_form(const Model& model, const Eigen::VectorXd& y) {
  const Vec3 p_NoBo_N = y.segment<3>(EulerIndex::kPosition);
  const Vec3 a = y.segment<3>(EulerIndex::kAngles);
  const Mat3 R_NB = calc_R_NB_from_euler(EulerAngles{a.x(), a.y(), a.z()});
  RigidBodyState s;
  if (is_flat(model)) {
    s.position = p_NoBo_N;
    s.q = calc_q_from_R(R_NB);
  } else {
    const LocalNed& ned = model.local_ned();
    s.position = ned.calc_p_EoP_E(p_NoBo_N);
    const Geodetic geo = calc_geodetic(s.position, ned.ellipsoid());
    const Mat3 R_EB = calc_R_EN(geo.lat, geo.lon) * R_NB;
    s.q = calc_q_from_R(R_EB);
  }
  s.v_B = y.segment<3>(EulerIndex::kVelocity);
  s.w_IB_B = y.segment<3>(EulerIndex::kRates);
  const Eigen::Index extras = y.size() - kExtraOffsetEuler;
  StateVector x(kExtraOffsetModel + extras);
  pack_rigid_body(s, x);
  x.tail(extras) = y.tail(extras);
  return x;
}

Eigen::VectorXd calc_euler_form_rate(const Model& model, const Eigen::VectorXd& y, const StateVector& xdot,
                                     const FlightCondition& fc) {
  Eigen::VectorXd ydot(y.size());
  const Vec3 p_dot = xdot.segment<3>(StateIndex::kPosition);
  // Flat: p_NoBo_N is the state. Ellipsoidal: p_NoBo_N = R_NE(No) (p_EoBo_E - p_EoNo_E).
  ydot.segment<3>(EulerIndex::kPosition) = is_flat(model) ? p_dot : Vec3(model.local_ned().R_EN().transpose() * p_dot);
  ydot.segment<3>(EulerIndex::kVelocity) = xdot.segment<3>(StateIndex::kVelocity);
  const Vec3 a = y.segment<3>(EulerIndex::kAngles);
  ydot.segment<3>(EulerIndex::kAngles) = calc_euler_rates(EulerAngles{a.x(), a.y(), a.z()}, fc.w_NB_B).rates;
  ydot.segment<3>(EulerIndex::kRates) = xdot.segment<3>(StateIndex::kRates);
  const Eigen::Index extras = y.size() - kExtraOffsetEuler;
  ydot.tail(extras) = xdot.tail(extras);
  return ydot;
}

}  // namespace uavdyn::internal
