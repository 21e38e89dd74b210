#include "analysis/internal/residualize.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <limits>

#include "analysis/internal/euler_form.hpp"
#include "uavdyn/core/error.hpp"

namespace uavdyn::internal {
namespace {

constexpr Eigen::Index kRigid = EulerIndex::kRigidBodyCount;

Eigen::Index index_of(const std::vector<std::string>& names, const std::string& name, const std::string& what,
                      const std::string& caller) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    throw ConfigError(caller + ": the model has no " + what + " '" + name + "'");
  }
  return static_cast<Eigen::Index>(it - names.begin());
}

/// The extra states that something else depends on: an extra state whose column of A (apart from
/// its own diagonal) and of C is zero drives nothing, and leaving it out is exact for the rest.
/// Applied until no such state is left (a chain of inert states goes entirely).
std::vector<Eigen::Index> influential_extra_states(const LinearModel& e) {
  std::vector<Eigen::Index> keep;
  for (Eigen::Index k = kRigid; k < e.A.rows(); ++k) {
    keep.push_back(k);
  }
  bool removed = true;
  while (removed) {
    removed = false;
    for (auto it = keep.begin(); it != keep.end(); ++it) {
      const Eigen::Index k = *it;
      bool drives = e.C.rows() > 0 && e.C.col(k).cwiseAbs().maxCoeff() > 0.0;
      for (Eigen::Index i = 0; i < kRigid && !drives; ++i) {
        drives = e.A(i, k) != 0.0;
      }
      for (const Eigen::Index i : keep) {
        drives = drives || (i != k && e.A(i, k) != 0.0);
      }
      if (!drives) {
        keep.erase(it);
        removed = true;
        break;
      }
    }
  }
  return keep;
}

}  // namespace

LinearModel residualize_extra_states(const LinearModel& e, const std::string& caller) {
  const std::vector<std::string> rigid = euler_rigid_body_state_names();
  const Eigen::Index n = e.A.rows();
  const bool euler = static_cast<Eigen::Index>(e.state_names.size()) == n && e.A.cols() == n && n >= kRigid &&
                     std::equal(rigid.begin(), rigid.end(), e.state_names.begin()) && e.B.rows() == n;
  if (!euler) {
    throw ConfigError(caller + ": the model is not in the Euler form (states north_m ... r_radps, then the extra " +
                      "states): linearize it with AttitudeForm::euler");
  }
  const bool outputs = e.C.rows() > 0;
  LinearModel r;
  r.state_names = rigid;
  r.input_names = e.input_names;
  r.output_names = e.output_names;
  r.A = e.A.topLeftCorner(kRigid, kRigid);
  r.B = e.B.topRows(kRigid);
  r.C = outputs ? Eigen::MatrixXd(e.C.leftCols(kRigid)) : Eigen::MatrixXd(0, kRigid);
  r.D = outputs ? e.D : Eigen::MatrixXd(0, e.B.cols());
  const std::vector<Eigen::Index> z = influential_extra_states(e);
  if (z.empty()) {
    return r;
  }
  std::vector<Eigen::Index> x(static_cast<size_t>(kRigid));
  for (Eigen::Index i = 0; i < kRigid; ++i) {
    x[static_cast<size_t>(i)] = i;
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(e.A(z, z));
  if (!lu.isInvertible()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    r.A.setConstant(nan);
    r.B.setConstant(nan);
    r.C.setConstant(nan);
    r.D.setConstant(nan);
    return r;
  }
  const Eigen::MatrixXd X = lu.solve(e.A(z, x));           // A22^-1 A21
  const Eigen::MatrixXd Y = lu.solve(e.B(z, Eigen::all));  // A22^-1 B2
  r.A -= e.A(x, z) * X;
  r.B -= e.A(x, z) * Y;
  if (outputs) {
    r.C -= e.C(Eigen::all, z) * X;
    r.D -= e.C(Eigen::all, z) * Y;
  }
  return r;
}

LinearModel select_states_and_inputs(const LinearModel& m, const std::vector<std::string>& states,
                                     const std::vector<std::string>& inputs, const std::string& caller) {
  const auto ns = static_cast<Eigen::Index>(states.size());
  std::vector<Eigen::Index> is, iu;
  Eigen::VectorXd sign = Eigen::VectorXd::Ones(ns);
  for (Eigen::Index k = 0; k < ns; ++k) {
    const std::string& name = states[static_cast<size_t>(k)];
    is.push_back(index_of(m.state_names, name == "h_m" ? "down_m" : name, "state", caller));
    sign[k] = name == "h_m" ? -1.0 : 1.0;
  }
  for (const std::string& name : inputs) {
    iu.push_back(index_of(m.input_names, name, "input", caller));
  }
  LinearModel s;
  s.state_names = states;
  s.input_names = inputs;
  s.output_names = m.output_names;
  s.A = sign.asDiagonal() * m.A(is, is) * sign.asDiagonal();
  s.B = sign.asDiagonal() * m.B(is, iu);
  s.C = m.C(Eigen::all, is) * sign.asDiagonal();
  s.D = m.D(Eigen::all, iu);
  return s;
}

}  // namespace uavdyn::internal
