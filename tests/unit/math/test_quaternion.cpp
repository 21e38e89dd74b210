// Tests of uavdyn/math/quaternion.hpp: quaternion <-> DCM (against Eigen's independent conversion
// and hand-written rotations), Shepperd's method in each of its four pivot branches, Euler <->
// quaternion round trips over a dense grid, the sign ambiguity q ~ -q, axis-angle round trips
// (angle 0 and pi included) and Rodrigues' formula against the quaternion-derived DCM.

#include "uavdyn/math/quaternion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "uavdyn/math/euler.hpp"
#include "uavdyn/math/rotation.hpp"
#include "uavdyn/math/types.hpp"

namespace uavdyn {
namespace {

/// DCM elements from a unit quaternion: quadratic in components of size <= 1, ~10 roundings; and
/// Eigen's implementation of the same map rounds differently: a few tens of ulp of 1.
constexpr double kDcmTol = 1e-14;
/// Quaternion components from Shepperd's method: the pivot component is >= 1/2, so the sqrt and
/// the division by it lose nothing; a few tens of ulp of the unit components.
constexpr double kQuatTol = 1e-14;
/// DCM rebuilt after a round trip through another representation: two maps of ~kDcmTol each.
constexpr double kRoundTripDcmTol = 2e-14;
/// Angles from atan2 of DCM elements computed from a quaternion: those elements carry absolute
/// errors of a few ulp, so roll and yaw err by ~ulp / cos(pitch); off gimbal lock the grid has
/// cos(pitch) >= 0.13, so ~10 ulp of pi ~ 1e-14 rad.
constexpr double kRoundTripAngleTol = 1e-13;
/// Axis-angle from a quaternion: angle = 2 atan2(|v|, w) is within a few ulp; the axis v / |v| is
/// within a few ulp of unit size for angles not near 0.
constexpr double kAxisAngleTol = 1e-14;

double max_abs(const Mat3& M) { return M.cwiseAbs().maxCoeff(); }
double angle_diff(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * kPi)); }

/// Distance between two quaternions as rotations: q and -q are the same rotation.
double quat_dist(const Quat& a, const Quat& b) {
  return std::min((to_wxyz(a) - to_wxyz(b)).cwiseAbs().maxCoeff(),
                  (to_wxyz(a) + to_wxyz(b)).cwiseAbs().maxCoeff());
}

std::string to_string(const EulerAngles& e) {
  std::ostringstream os;
  os << "(roll, pitch, yaw) = (" << e.roll * kDegPerRad << ", " << e.pitch * kDegPerRad << ", "
     << e.yaw * kDegPerRad << ") deg";
  return os.str();
}

/// Roll and yaw every 15 deg in [-180, 180], pitch every 7.5 deg in [-90, 90], ends included.
void for_each_grid_point(const std::function<void(const EulerAngles&)>& f) {
  for (int i_roll = -12; i_roll <= 12; ++i_roll) {
    for (int i_pitch = -12; i_pitch <= 12; ++i_pitch) {
      for (int i_yaw = -12; i_yaw <= 12; ++i_yaw) {
        f(EulerAngles{15.0 * i_roll * kRadPerDeg, 7.5 * i_pitch * kRadPerDeg,
                      15.0 * i_yaw * kRadPerDeg});
      }
    }
  }
}

/// Independent reference: the active rotation by `angle` about unit `n` from Eigen.
Mat3 eigen_R(const Vec3& n, double angle) {
  return Eigen::AngleAxisd(angle, n.normalized()).toRotationMatrix();
}

/// Random unit quaternions (uniform on the sphere, fixed seed).
std::vector<Quat> random_quaternions(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<Quat> out;
  for (int i = 0; i < n; ++i) {
    out.push_back(Quat(n01(gen), n01(gen), n01(gen), n01(gen)).normalized());
  }
  return out;
}

// ---- conventions -------------------------------------------------------------------------------

TEST(Quaternion, ScalarFirstConversions) {
  const Quat q(0.1, 0.2, 0.3, 0.4);
  EXPECT_EQ(to_wxyz(q), Vec4(0.1, 0.2, 0.3, 0.4));
  const Quat p = from_wxyz(Vec4(0.5, -0.6, 0.7, -0.8));
  EXPECT_EQ(p.w(), 0.5);
  EXPECT_EQ(p.x(), -0.6);
  EXPECT_EQ(p.y(), 0.7);
  EXPECT_EQ(p.z(), -0.8);
}

TEST(Quaternion, RotationAboutAxisIsActiveTransposeOfTextRotation) {
  // q = (cos a/2, sin a/2 e_i) rotates vectors by +a about e_i: the transpose of the passive
  // rotation of the text.
  for (const double a : {0.4, -1.3, 2.9}) {
    const double c = std::cos(0.5 * a), s = std::sin(0.5 * a);
    EXPECT_LE(max_abs(calc_R_from_q(Quat(c, s, 0, 0)) - calc_rot_x(a).transpose()), kDcmTol);
    EXPECT_LE(max_abs(calc_R_from_q(Quat(c, 0, s, 0)) - calc_rot_y(a).transpose()), kDcmTol);
    EXPECT_LE(max_abs(calc_R_from_q(Quat(c, 0, 0, s)) - calc_rot_z(a).transpose()), kDcmTol);
  }
  // 90 deg about z turns the x axis into the y axis.
  const double h = std::sqrt(0.5);
  EXPECT_LE((calc_R_from_q(Quat(h, 0, 0, h)) * Vec3::UnitX() - Vec3::UnitY()).norm(), kDcmTol);
}

TEST(Quaternion, DcmMatchesEigenAndIsRotation) {
  for (const Quat& q : random_quaternions(500, 7)) {
    const Mat3 R = calc_R_from_q(q);
    EXPECT_LE(max_abs(R - q.toRotationMatrix()), kDcmTol);
    EXPECT_TRUE(is_rotation_matrix(R, kDcmTol));
  }
}

TEST(Quaternion, DcmNormalizesItsInput) {
  const Quat q = Quat(0.3, -0.5, 0.1, 0.8).normalized();
  const Quat q_scaled(2.5 * q.w(), 2.5 * q.x(), 2.5 * q.y(), 2.5 * q.z());
  EXPECT_LE(max_abs(calc_R_from_q(q_scaled) - q.toRotationMatrix()), kDcmTol);
  const Quat q_small(1e-150 * q.w(), 1e-150 * q.x(), 1e-150 * q.y(), 1e-150 * q.z());
  EXPECT_LE(max_abs(calc_R_from_q(q_small) - q.toRotationMatrix()), kDcmTol);
  EXPECT_EQ(calc_R_from_q(Quat(0.0, 0.0, 0.0, 0.0)), Mat3::Identity());  // documented: no NaN
}

TEST(Quaternion, HamiltonProductComposesLikeDcms) {
  // Hamilton convention: R(q1 q2) = R(q1) R(q2), so q_NC = q_NB q_BC chains like R_NC = R_NB R_BC.
  const auto qs = random_quaternions(40, 11);
  for (size_t i = 0; i + 1 < qs.size(); ++i) {
    const Mat3 lhs = calc_R_from_q(qs[i] * qs[i + 1]);
    const Mat3 rhs = calc_R_from_q(qs[i]) * calc_R_from_q(qs[i + 1]);
    EXPECT_LE(max_abs(lhs - rhs), kRoundTripDcmTol);
  }
}

TEST(Quaternion, SignDoesNotChangeRotation) {
  for (const Quat& q : random_quaternions(200, 3)) {
    const Quat minus_q(-q.w(), -q.x(), -q.y(), -q.z());
    EXPECT_EQ(calc_R_from_q(q), calc_R_from_q(minus_q));  // quadratic in q: bit for bit
    const EulerAngles a = calc_euler_from_q(q), b = calc_euler_from_q(minus_q);
    EXPECT_EQ(a.roll, b.roll);
    EXPECT_EQ(a.pitch, b.pitch);
    EXPECT_EQ(a.yaw, b.yaw);
    // Both signs come back from the DCM as the representative with qw >= 0.
    const Quat back = calc_q_from_R(calc_R_from_q(minus_q));
    EXPECT_GE(back.w(), 0.0);
    EXPECT_LE(quat_dist(back, q), kQuatTol);
    const Quat expected = q.w() >= 0.0 ? q : minus_q;
    EXPECT_LE((to_wxyz(back) - to_wxyz(expected)).cwiseAbs().maxCoeff(), kQuatTol);
  }
}

// ---- DCM -> quaternion (Shepperd) --------------------------------------------------------------

/// Index of the largest of (trace, R11, R22, R33): the pivot Shepperd's method should use.
int shepperd_pivot(const Mat3& R) {
  const std::array<double, 4> p{R.trace(), R(0, 0), R(1, 1), R(2, 2)};
  return static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
}

struct ShepperdCase {
  const char* name;
  Vec3 axis;
  double angle;
  int pivot;  // 0: trace (qw), 1: R11 (qx), 2: R22 (qy), 3: R33 (qz)
};

const ShepperdCase kShepperdCases[] = {
    {"identity", Vec3(1, 0, 0), 0.0, 0},
    {"near identity", Vec3(0.3, -0.5, 0.8), 1e-3, 0},
    {"90 deg, generic axis", Vec3(-0.2, 0.4, 0.1), 0.5 * kPi, 0},
    {"180 deg about x", Vec3(1, 0, 0), kPi, 1},
    {"~180 deg about x", Vec3(1, 0.05, -0.03), kPi - 0.02, 1},
    {"180 deg about y", Vec3(0, 1, 0), kPi, 2},
    {"~180 deg about y", Vec3(-0.04, 1, 0.06), kPi - 0.01, 2},
    {"180 deg about z", Vec3(0, 0, 1), kPi, 3},
    {"~180 deg about z", Vec3(0.02, 0.03, -1), kPi - 0.03, 3},
    {"~180 deg about -x", Vec3(-1, 0.1, 0.2), 3.0, 1},
};

TEST(Quaternion, ShepperdAllFourPivotBranches) {
  std::array<int, 4> n_per_branch{};
  for (const ShepperdCase& c : kShepperdCases) {
    SCOPED_TRACE(c.name);
    const Vec3 n = c.axis.normalized();
    const Mat3 R = eigen_R(n, c.angle);
    ASSERT_EQ(shepperd_pivot(R), c.pivot) << "the case does not exercise the intended branch";
    ++n_per_branch[static_cast<size_t>(c.pivot)];
    const Quat q = calc_q_from_R(R);
    // Expected: (cos(angle/2), sin(angle/2) n), sign free only at angle = pi where qw = 0.
    const Quat expected(std::cos(0.5 * c.angle), std::sin(0.5 * c.angle) * n.x(),
                        std::sin(0.5 * c.angle) * n.y(), std::sin(0.5 * c.angle) * n.z());
    EXPECT_LE(quat_dist(q, expected), kQuatTol);
    EXPECT_GE(q.w(), 0.0);
    EXPECT_NEAR(q.norm(), 1.0, kQuatTol);
    EXPECT_LE(max_abs(calc_R_from_q(q) - R), kRoundTripDcmTol);
  }
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_GE(n_per_branch[k], 2) << "branch " << k;
  }
}

TEST(Quaternion, ShepperdExactHalfTurnsGiveExactQuaternions) {
  Mat3 Rx, Ry, Rz;
  Rx << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  Ry << -1, 0, 0, 0, 1, 0, 0, 0, -1;
  Rz << -1, 0, 0, 0, -1, 0, 0, 0, 1;
  EXPECT_EQ(to_wxyz(calc_q_from_R(Rx)).cwiseAbs(), Vec4(0, 1, 0, 0));
  EXPECT_EQ(to_wxyz(calc_q_from_R(Ry)).cwiseAbs(), Vec4(0, 0, 1, 0));
  EXPECT_EQ(to_wxyz(calc_q_from_R(Rz)).cwiseAbs(), Vec4(0, 0, 0, 1));
  EXPECT_EQ(to_wxyz(calc_q_from_R(Mat3::Identity())), Vec4(1, 0, 0, 0));
}

TEST(Quaternion, DcmToQuaternionToDcmRandom) {
  double worst = 0.0;
  for (const Quat& q : random_quaternions(5000, 99)) {
    const Mat3 R = q.toRotationMatrix();
    const Quat back = calc_q_from_R(R);
    EXPECT_GE(back.w(), 0.0);
    EXPECT_LE(quat_dist(back, q), kQuatTol);
    worst = std::max(worst, max_abs(calc_R_from_q(back) - R));
  }
  EXPECT_LE(worst, kRoundTripDcmTol);
}

TEST(Quaternion, DcmToQuaternionToDcmOnGrid) {
  double worst = 0.0;
  EulerAngles worst_at;
  std::array<int, 4> n_per_branch{};
  for_each_grid_point([&](const EulerAngles& e) {
    const Mat3 R = calc_R_NB_from_euler(e);
    ++n_per_branch[static_cast<size_t>(shepperd_pivot(R))];
    const double err = max_abs(calc_R_from_q(calc_q_from_R(R)) - R);
    if (err > worst) {
      worst = err;
      worst_at = e;
    }
  });
  EXPECT_LE(worst, kRoundTripDcmTol) << "worst at " << to_string(worst_at);
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_GT(n_per_branch[k], 0) << "branch " << k;
  }
}

// ---- Euler <-> quaternion ----------------------------------------------------------------------

TEST(Quaternion, FromEulerMatchesProductOfAxisQuaternions) {
  for_each_grid_point([&](const EulerAngles& e) {
    const Quat expected = Quat(Eigen::AngleAxisd(e.yaw, Vec3::UnitZ())) *
                          Quat(Eigen::AngleAxisd(e.pitch, Vec3::UnitY())) *
                          Quat(Eigen::AngleAxisd(e.roll, Vec3::UnitX()));
    const Quat q = calc_q_from_euler(e);
    EXPECT_GE(q.w(), 0.0) << to_string(e);
    EXPECT_LE(quat_dist(q, expected), kQuatTol) << to_string(e);
    EXPECT_NEAR(q.norm(), 1.0, kQuatTol) << to_string(e);
  });
}

TEST(Quaternion, FromEulerGivesSameDcmAsEuler) {
  double worst = 0.0;
  EulerAngles worst_at;
  for_each_grid_point([&](const EulerAngles& e) {
    const double err = max_abs(calc_R_from_q(calc_q_from_euler(e)) - calc_R_NB_from_euler(e));
    if (err > worst) {
      worst = err;
      worst_at = e;
    }
  });
  EXPECT_LE(worst, kRoundTripDcmTol) << "worst at " << to_string(worst_at);
}

TEST(Quaternion, EulerToQuaternionToEulerOnGrid) {
  double worst_dcm = 0.0, worst_angle = 0.0;
  EulerAngles worst_dcm_at, worst_angle_at;
  for_each_grid_point([&](const EulerAngles& e) {
    const EulerAngles back = calc_euler_from_q(calc_q_from_euler(e));
    const double err_dcm = max_abs(calc_R_NB_from_euler(back) - calc_R_NB_from_euler(e));
    if (err_dcm > worst_dcm) {
      worst_dcm = err_dcm;
      worst_dcm_at = e;
    }
    EXPECT_TRUE(back.roll > -kPi && back.roll <= kPi) << to_string(e);
    EXPECT_TRUE(back.yaw > -kPi && back.yaw <= kPi) << to_string(e);
    if (std::abs(std::cos(e.pitch)) < 1e-6) {
      return;  // gimbal lock: only the DCM is unique
    }
    const double err_angle = std::max({angle_diff(back.roll, e.roll), std::abs(back.pitch - e.pitch),
                                       angle_diff(back.yaw, e.yaw)});
    if (err_angle > worst_angle) {
      worst_angle = err_angle;
      worst_angle_at = e;
    }
  });
  EXPECT_LE(worst_dcm, kRoundTripDcmTol) << "worst at " << to_string(worst_dcm_at);
  EXPECT_LE(worst_angle, kRoundTripAngleTol) << "worst at " << to_string(worst_angle_at);
}

TEST(Quaternion, EulerFromQuaternionNearGimbalLock) {
  // Close to pitch = +-90 deg the DCM elements that give roll and yaw have size c = cos(pitch)
  // but, computed from a quaternion, absolute errors of a few ulp: roll and yaw each err by
  // ~3 eps / c and the rebuilt DCM by up to the sum, so <= 8 eps / c outside the gimbal-lock
  // threshold. Inside it (c < kGimbalLockCosPitch) the lock rule drops terms of size c: <= 2 c.
  // The worst case is just above the threshold, ~3 eps / kGimbalLockCosPitch ~ 7e-7.
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  for (const double delta : {1e-12, 5e-10, 9e-10, 1.1e-9, 2e-9, 1e-8, 1e-6, 1e-3}) {
    for (const double sign : {1.0, -1.0}) {
      double worst = 0.0;
      for (double roll = -3.0; roll < 3.1; roll += 0.37) {
        for (double yaw = -3.1; yaw < 3.1; yaw += 0.41) {
          const EulerAngles e{roll, sign * (0.5 * kPi - delta), yaw};
          const Quat q = calc_q_from_euler(e);
          const Mat3 R = calc_R_from_q(q);
          worst = std::max(worst, max_abs(calc_R_NB_from_euler(calc_euler_from_q(q)) - R));
        }
      }
      const double c = std::cos(0.5 * kPi - delta);
      const double bound = c < kGimbalLockCosPitch ? 2.0 * c + kRoundTripDcmTol
                                                   : 8.0 * kEps / c + kRoundTripDcmTol;
      EXPECT_LE(worst, bound) << "pitch = " << sign << " * (90 deg - " << delta << " rad)";
    }
  }
}

TEST(Quaternion, QuaternionToEulerToQuaternionRandom) {
  // Near gimbal lock the round trip is ill-conditioned: roll and yaw come from DCM elements of
  // size cos(pitch), so an error of one ulp in one element (the DCM's own rounding) moves them by
  // ~ulp / cos(pitch) and the rebuilt quaternion by half that. Seen at pitch -89.80 deg: DCM
  // elements within 1 ulp of the correctly rounded ones, round trip 2.5e-14. The bound below
  // allows 4 ulp in the DCM: 4.4e-16 / cos(pitch), 1.3e-13 there, below kQuatTol off gimbal lock.
  constexpr double kDcmUlps = 4.0 * std::numeric_limits<double>::epsilon();
  for (const Quat& q : random_quaternions(2000, 5)) {
    const EulerAngles e = calc_euler_from_q(q);
    const Quat back = calc_q_from_euler(e);
    const double tol = kQuatTol + 0.5 * kDcmUlps / std::abs(std::cos(e.pitch));
    EXPECT_LE(quat_dist(back, q), tol) << to_string(e);
  }
}

// ---- axis-angle and Rodrigues ------------------------------------------------------------------

TEST(Quaternion, AxisAngleRoundTrip) {
  const Vec3 axes[] = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(0.3, -0.4, 0.5).normalized(),
                       Vec3(-0.9, 0.1, 0.2).normalized()};
  for (const Vec3& n : axes) {
    for (const double angle : {1e-6, 0.3, 1.0, 0.5 * kPi, 2.5, kPi - 1e-6}) {
      const AxisAngle back = calc_axis_angle_from_q(calc_q_from_axis_angle({n, angle}));
      EXPECT_NEAR(back.angle, angle, kAxisAngleTol) << n.transpose() << " " << angle;
      // For small angles the axis is v/|v| with |v| ~ angle/2: relative error still a few ulp.
      EXPECT_LE((back.axis - n).norm(), kAxisAngleTol) << n.transpose() << " " << angle;
    }
  }
}

TEST(Quaternion, AxisAngleAtZeroAndPi) {
  const Vec3 n = Vec3(0.2, 0.6, -0.3).normalized();
  // Angle 0: the identity quaternion, and the documented axis x.
  const Quat q0 = calc_q_from_axis_angle({n, 0.0});
  EXPECT_EQ(to_wxyz(q0), Vec4(1, 0, 0, 0));
  const AxisAngle aa0 = calc_axis_angle_from_q(q0);
  EXPECT_EQ(aa0.angle, 0.0);
  EXPECT_EQ(aa0.axis, Vec3::UnitX());
  // Angle pi: qw = cos(pi/2) ~ 6e-17 >= 0, so the axis keeps its sign.
  const Quat qpi = calc_q_from_axis_angle({n, kPi});
  EXPECT_NEAR(qpi.w(), 0.0, kQuatTol);
  EXPECT_LE((qpi.vec() - n).norm(), kQuatTol);
  const AxisAngle aapi = calc_axis_angle_from_q(qpi);
  EXPECT_NEAR(aapi.angle, kPi, kAxisAngleTol);
  EXPECT_LE((aapi.axis - n).norm(), kAxisAngleTol);
  // The same half turn written with qw slightly negative comes back as angle <= pi about -n or n
  // (both are the same rotation): check the rotation, not the sign.
  const Quat qpi_neg(-1e-17, n.x(), n.y(), n.z());
  const AxisAngle aa_neg = calc_axis_angle_from_q(qpi_neg);
  EXPECT_LE(aa_neg.angle, kPi);
  EXPECT_LE(max_abs(calc_R_from_axis_angle(aa_neg) - eigen_R(n, kPi)), kDcmTol);
}

TEST(Quaternion, AxisAngleOutsideZeroPiIsMappedBack) {
  const Vec3 n = Vec3(0.5, -0.5, 0.7).normalized();
  // A rotation of 3 pi / 2 about n is pi / 2 about -n; one of -0.8 about n is 0.8 about -n.
  const AxisAngle a = calc_axis_angle_from_q(calc_q_from_axis_angle({n, 1.5 * kPi}));
  EXPECT_NEAR(a.angle, 0.5 * kPi, kAxisAngleTol);
  EXPECT_LE((a.axis + n).norm(), kAxisAngleTol);
  const AxisAngle b = calc_axis_angle_from_q(calc_q_from_axis_angle({n, -0.8}));
  EXPECT_NEAR(b.angle, 0.8, kAxisAngleTol);
  EXPECT_LE((b.axis + n).norm(), kAxisAngleTol);
  // A non-unit axis is normalized.
  const Quat q = calc_q_from_axis_angle({3.0 * n, 0.6});
  EXPECT_NEAR(q.norm(), 1.0, kQuatTol);
  EXPECT_LE(quat_dist(q, Quat(Eigen::AngleAxisd(0.6, n))), kQuatTol);
}

TEST(Quaternion, RodriguesMatchesQuaternionDcmAndEigen) {
  const Vec3 axes[] = {Vec3(1, 0, 0), Vec3(0, 0, -1), Vec3(0.3, -0.4, 0.5), Vec3(-2.0, 1.0, 0.5)};
  for (const Vec3& axis : axes) {
    for (const double angle : {0.0, 1e-8, 0.4, -1.2, 2.0, kPi, 4.0}) {
      const AxisAngle aa{axis, angle};
      const Mat3 R = calc_R_from_axis_angle(aa);
      EXPECT_LE(max_abs(R - calc_R_from_q(calc_q_from_axis_angle(aa))), kDcmTol)
          << axis.transpose() << " " << angle;
      EXPECT_LE(max_abs(R - eigen_R(axis, angle)), kDcmTol) << axis.transpose() << " " << angle;
      EXPECT_TRUE(is_rotation_matrix(R, kDcmTol));
      // The axis is unchanged by the rotation.
      const Vec3 n = axis.normalized();
      EXPECT_LE((R * n - n).norm(), kDcmTol);
    }
  }
  // About x it is the transpose (active form) of the text's passive rotation.
  for (const double angle : {0.3, -2.0}) {
    EXPECT_LE(max_abs(calc_R_from_axis_angle({Vec3::UnitX(), angle}) - calc_rot_x(angle).transpose()),
              kDcmTol);
  }
}

TEST(Quaternion, AxisAngleOfDcmRoundTrip) {
  // DCM -> quaternion -> axis-angle -> Rodrigues DCM gives the DCM back.
  for (const Quat& q : random_quaternions(500, 17)) {
    const Mat3 R = q.toRotationMatrix();
    const Mat3 back = calc_R_from_axis_angle(calc_axis_angle_from_q(calc_q_from_R(R)));
    EXPECT_LE(max_abs(back - R), kRoundTripDcmTol);
  }
}

}  // namespace
}  // namespace uavdyn
