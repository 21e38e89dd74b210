// math: 3-2-1 Euler angles, quaternions (scalar first) and DCMs over arrays of N rows; the loops
// call uavdyn/math/euler.hpp and uavdyn/math/quaternion.hpp. Every input is checked first
// (uavdyn/math/validate_rotation.hpp): angles finite and pitch in [-pi/2, pi/2], quaternions unit
// within 1e-6, DCMs proper rotations within 1e-6; the first bad row raises ConfigError (a
// ValueError) naming the argument, the row, the value and the rule.
#include <fmt/format.h>

#include "bindings.hpp"
#include "uavdyn/math/euler.hpp"
#include "uavdyn/math/quaternion.hpp"
#include "uavdyn/math/validate_rotation.hpp"

namespace uavdyn::python {

namespace {

Quat quaternion_row(const double* q) { return Quat(q[0], q[1], q[2], q[3]); }

void store(const Mat3& R, double* out) {
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      out[3 * a + b] = R(a, b);  // row-major: out[i, a, b] = R(a, b)
    }
  }
}

}  // namespace

Mat3 load_matrix(const double* in) {
  Mat3 R;
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      R(a, b) = in[3 * a + b];
    }
  }
  return R;
}

py::ssize_t checked_euler_rows(const Array& roll, const Array& pitch, const Array& yaw) {
  const py::ssize_t n = rows_of(roll, "roll_rad");
  rows_of(pitch, "pitch_rad");
  rows_of(yaw, "yaw_rad");
  require_rows(pitch, "pitch_rad", n, "roll_rad");
  require_rows(yaw, "yaw_rad", n, "roll_rad");
  require_finite_rows(roll, "roll_rad");
  require_finite_rows(yaw, "yaw_rad");
  const double* p = pitch.data();
  for (py::ssize_t i = 0; i < n; ++i) {
    if (const auto rule = check_pitch_rad(p[i])) {
      throw_bad_row("pitch_rad", i, n, fmt::format("{}", p[i]), *rule);
    }
  }
  return n;
}

py::ssize_t checked_quaternion_rows(const Array& q_NB) {
  const py::ssize_t n = rows_of(q_NB, "q_NB", {4});
  const double* q = q_NB.data();
  for (py::ssize_t i = 0; i < n; ++i) {
    const Vec4 v(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
    if (const auto rule = check_unit_quaternion(v)) {
      throw_bad_row("q_NB", i, n, format_quaternion(v), *rule);
    }
  }
  return n;
}

py::ssize_t checked_dcm_rows(const Array& R_NB) {
  const py::ssize_t n = rows_of(R_NB, "R_NB", {3, 3});
  const double* R = R_NB.data();
  for (py::ssize_t i = 0; i < n; ++i) {
    const Mat3 Ri = load_matrix(R + 9 * i);
    if (const auto rule = check_rotation_matrix(Ri)) {
      throw_bad_row("R_NB", i, n, format_matrix(Ri), *rule);
    }
  }
  return n;
}

namespace {

py::array_t<double> euler_to_quaternion(const Array& roll, const Array& pitch, const Array& yaw) {
  const py::ssize_t n = checked_euler_rows(roll, pitch, yaw);
  py::array_t<double> out = new_array({n, 4});
  const double *r = roll.data(), *p = pitch.data(), *y = yaw.data();
  double* q = out.mutable_data();
  {
    py::gil_scoped_release nogil;
    for (py::ssize_t i = 0; i < n; ++i) {
      const Vec4 v = to_wxyz(calc_q_from_euler(EulerAngles{r[i], p[i], y[i]}));
      for (int k = 0; k < 4; ++k) {
        q[4 * i + k] = v[k];
      }
    }
  }
  return out;
}

py::tuple quaternion_to_euler(const Array& q_NB) {
  const py::ssize_t n = checked_quaternion_rows(q_NB);
  py::array_t<double> roll = new_array({n}), pitch = new_array({n}), yaw = new_array({n});
  const double* q = q_NB.data();
  double *r = roll.mutable_data(), *p = pitch.mutable_data(), *y = yaw.mutable_data();
  {
    py::gil_scoped_release nogil;
    for (py::ssize_t i = 0; i < n; ++i) {
      const EulerAngles e = calc_euler_from_q(quaternion_row(q + 4 * i));
      r[i] = e.roll;
      p[i] = e.pitch;
      y[i] = e.yaw;
    }
  }
  return py::make_tuple(roll, pitch, yaw);
}

py::array_t<double> euler_to_dcm(const Array& roll, const Array& pitch, const Array& yaw) {
  const py::ssize_t n = checked_euler_rows(roll, pitch, yaw);
  py::array_t<double> out = new_array({n, 3, 3});
  const double *r = roll.data(), *p = pitch.data(), *y = yaw.data();
  double* R = out.mutable_data();
  {
    py::gil_scoped_release nogil;
    for (py::ssize_t i = 0; i < n; ++i) {
      store(calc_R_NB_from_euler(EulerAngles{r[i], p[i], y[i]}), R + 9 * i);
    }
  }
  return out;
}

py::array_t<double> quaternion_to_dcm(const Array& q_NB) {
  const py::ssize_t n = checked_quaternion_rows(q_NB);
  py::array_t<double> out = new_array({n, 3, 3});
  const double* q = q_NB.data();
  double* R = out.mutable_data();
  {
    py::gil_scoped_release nogil;
    for (py::ssize_t i = 0; i < n; ++i) {
      store(calc_R_from_q(quaternion_row(q + 4 * i)), R + 9 * i);
    }
  }
  return out;
}

py::array_t<double> dcm_to_quaternion(const Array& R_NB) {
  const py::ssize_t n = checked_dcm_rows(R_NB);
  py::array_t<double> out = new_array({n, 4});
  const double* R = R_NB.data();
  double* q = out.mutable_data();
  {
    py::gil_scoped_release nogil;
    for (py::ssize_t i = 0; i < n; ++i) {
      const Vec4 v = to_wxyz(calc_q_from_R(load_matrix(R + 9 * i)));
      for (int k = 0; k < 4; ++k) {
        q[4 * i + k] = v[k];
      }
    }
  }
  return out;
}

py::tuple dcm_to_euler(const Array& R_NB) {
  const py::ssize_t n = checked_dcm_rows(R_NB);
  py::array_t<double> roll = new_array({n}), pitch = new_array({n}), yaw = new_array({n});
  const double* R = R_NB.data();
  double *r = roll.mutable_data(), *p = pitch.mutable_data(), *y = yaw.mutable_data();
  {
    py::gil_scoped_release nogil;
    for (py::ssize_t i = 0; i < n; ++i) {
      const EulerAngles e = calc_euler_from_R_NB(load_matrix(R + 9 * i));
      r[i] = e.roll;
      p[i] = e.pitch;
      y[i] = e.yaw;
    }
  }
  return py::make_tuple(roll, pitch, yaw);
}

}  // namespace

void bind_math(py::module_& m) {
  m.def("euler_to_quaternion", &euler_to_quaternion, py::arg("roll_rad"), py::arg("pitch_rad"), py::arg("yaw_rad"),
        "q_NB (N, 4), scalar first (qw, qx, qy, qz), qw >= 0, from 3-2-1 Euler angles (rad), each of "
        "shape (N,): q = qz(yaw) qy(pitch) qx(roll) (uavdyn::calc_q_from_euler). ConfigError for an angle that "
        "is not finite or a pitch outside [-pi/2, pi/2].");
  m.def("quaternion_to_euler", &quaternion_to_euler, py::arg("q_NB"),
        "3-2-1 Euler angles (roll_rad, pitch_rad, yaw_rad), each (N,), of q_NB (N, 4), scalar first, unit "
        "within 1e-6 (normalized first; ConfigError otherwise). roll and yaw in (-pi, pi], pitch in [-pi/2, pi/2]; at gimbal lock "
        "(|cos pitch| < 1e-9) roll = 0 and yaw carries the rotation about the vertical "
        "(uavdyn::calc_euler_from_q).");
  m.def("euler_to_dcm", &euler_to_dcm, py::arg("roll_rad"), py::arg("pitch_rad"), py::arg("yaw_rad"),
        "R_NB (N, 3, 3) = Rz(yaw) Ry(pitch) Rx(roll) from 3-2-1 Euler angles (rad), each (N,); "
        "v_N = R_NB v_B (uavdyn::calc_R_NB_from_euler). ConfigError for an angle that is not finite or a "
        "pitch outside [-pi/2, pi/2].");
  m.def("quaternion_to_dcm", &quaternion_to_dcm, py::arg("q_NB"),
        "R_NB (N, 3, 3) of q_NB (N, 4), scalar first, unit within 1e-6 (normalized first; ConfigError "
        "otherwise: a zero, non-finite or non-unit quaternion) (uavdyn::calc_R_from_q).");
  m.def("dcm_to_quaternion", &dcm_to_quaternion, py::arg("R_NB"),
        "q_NB (N, 4), scalar first, qw >= 0, of rotation matrices R_NB (N, 3, 3) by Shepperd's method "
        "(uavdyn::calc_q_from_R). ConfigError for a matrix that is not finite, not orthonormal within 1e-6 "
        "or improper (det -1).");
  m.def("dcm_to_euler", &dcm_to_euler, py::arg("R_NB"),
        "3-2-1 Euler angles (roll_rad, pitch_rad, yaw_rad), each (N,), of R_NB (N, 3, 3), with the "
        "gimbal-lock rule of quaternion_to_euler (uavdyn::calc_euler_from_R_NB); ConfigError as dcm_to_quaternion.");
}

}  // namespace uavdyn::python
