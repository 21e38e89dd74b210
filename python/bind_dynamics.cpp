// dynamics: the value types a control loop reads and writes: Controls, EulerAngles, AirData and
// the FlightCondition of a state. Members keep their C++ names plus a unit suffix. Controls and
// EulerAngles check every value on construction and on assignment (validate_controls.hpp,
// validate_rotation.hpp), so that a NaN command or angle is an error where it is written.
#include <fmt/format.h>

#include <cmath>

#include "bindings.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/vocabulary/controls.hpp"
#include "uavdyn/vocabulary/flight_condition.hpp"
#include "uavdyn/dynamics/validate_controls.hpp"
#include "uavdyn/math/euler.hpp"
#include "uavdyn/math/validate_rotation.hpp"

namespace uavdyn::python {

namespace {

py::array_t<double> vec3(const Vec3& v) {
  py::array_t<double> a = new_array({3});
  double* p = a.mutable_data();
  p[0] = v.x();
  p[1] = v.y();
  p[2] = v.z();
  return a;
}

py::array_t<double> mat3(const Mat3& R) {
  py::array_t<double> a = new_array({3, 3});
  double* p = a.mutable_data();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      p[3 * i + j] = R(i, j);
    }
  }
  return a;
}

/// `v` when it is a good command for Controls.<name> (validate_controls.hpp); else ConfigError
/// "Controls.throttle = 2: must be finite and in [0, 1]".
double checked_command(double v, const char* name, bool throttle) {
  if (const auto rule = throttle ? check_throttle_command(v) : check_surface_command(v)) {
    throw ConfigError(fmt::format("Controls.{} = {}: {}", name, v, *rule));
  }
  return v;
}

/// `v` when it is a good EulerAngles.<name> (finite; a pitch in [-pi/2, pi/2]); else ConfigError.
double checked_angle(double v, const char* name, bool pitch) {
  if (pitch) {
    if (const auto rule = check_pitch_rad(v)) {
      throw ConfigError(fmt::format("EulerAngles.{} = {}: {}", name, v, *rule));
    }
  } else if (!std::isfinite(v)) {
    throw ConfigError(fmt::format("EulerAngles.{} = {}: must be finite", name, v));
  }
  return v;
}

}  // namespace

void bind_dynamics(py::module_& m) {
  py::class_<Controls>(m, "Controls",
                       "Control commands held by the simulation (uavdyn::Controls). Deflections in rad "
                       "(trailing edge down positive for elevator and flaps; Beard & McLain's signs for "
                       "aileron and rudder), throttle 0..1. Every command must be finite and the throttle in "
                       "[0, 1] (the scenario reader's rule for controls.throttle): ConfigError otherwise, on "
                       "construction and on assignment. A surface command beyond its actuator's limits is "
                       "saturated there by the model's control system.")
      .def(py::init([](double elevator, double aileron, double rudder, double throttle, double flaps) {
             const Controls u{elevator, aileron, rudder, throttle, flaps};
             validate_controls(u, "Controls");
             return u;
           }),
           py::kw_only(), py::arg("elevator_rad") = 0.0, py::arg("aileron_rad") = 0.0, py::arg("rudder_rad") = 0.0,
           py::arg("throttle") = 0.0, py::arg("flaps_rad") = 0.0,
           "Controls(*, elevator_rad=0, aileron_rad=0, rudder_rad=0, throttle=0, flaps_rad=0)")
      .def_property("elevator_rad", [](const Controls& u) { return u.elevator; },
                    [](Controls& u, double v) { u.elevator = checked_command(v, "elevator_rad", false); },
                    "elevator deflection (rad), finite")
      .def_property("aileron_rad", [](const Controls& u) { return u.aileron; },
                    [](Controls& u, double v) { u.aileron = checked_command(v, "aileron_rad", false); },
                    "aileron deflection (rad), finite")
      .def_property("rudder_rad", [](const Controls& u) { return u.rudder; },
                    [](Controls& u, double v) { u.rudder = checked_command(v, "rudder_rad", false); },
                    "rudder deflection (rad), finite")
      .def_property("throttle", [](const Controls& u) { return u.throttle; },
                    [](Controls& u, double v) { u.throttle = checked_command(v, "throttle", true); },
                    "throttle (0..1)")
      .def_property("flaps_rad", [](const Controls& u) { return u.flaps; },
                    [](Controls& u, double v) { u.flaps = checked_command(v, "flaps_rad", false); },
                    "flap deflection (rad), finite")
      .def("__eq__",
           [](const Controls& a, const Controls& b) {
             return a.elevator == b.elevator && a.aileron == b.aileron && a.rudder == b.rudder &&
                    a.throttle == b.throttle && a.flaps == b.flaps;
           })
      .def("__copy__", [](const Controls& c) { return c; })
      .def("__deepcopy__", [](const Controls& c, py::dict) { return c; }, py::arg("memo"))
      .def("__repr__", [](const Controls& c) {
        return fmt::format("Controls(elevator_rad={}, aileron_rad={}, rudder_rad={}, throttle={}, flaps_rad={})",
                           c.elevator, c.aileron, c.rudder, c.throttle, c.flaps);
      });

  py::class_<Deflections>(m, "Deflections",
                          "Effective control deflections seen by the force models (uavdyn::Deflections): "
                          "after the mixer, the limits and the actuators' lag; rad, throttle 0..1.")
      .def_readonly("elevator_rad", &Deflections::elevator, "effective elevator (rad)")
      .def_readonly("aileron_rad", &Deflections::aileron, "effective aileron (rad)")
      .def_readonly("rudder_rad", &Deflections::rudder, "effective rudder (rad)")
      .def_readonly("throttle", &Deflections::throttle, "effective throttle (0..1)")
      .def_readonly("flaps_rad", &Deflections::flaps, "effective flaps (rad)")
      .def("__repr__", [](const Deflections& d) {
        return fmt::format("Deflections(elevator_rad={}, aileron_rad={}, rudder_rad={}, throttle={}, flaps_rad={})",
                           d.elevator, d.aileron, d.rudder, d.throttle, d.flaps);
      });

  py::class_<EulerAngles>(m, "EulerAngles",
                          "3-2-1 Euler angles of B relative to the local NED (rad): roll and yaw finite, pitch "
                          "finite and in [-pi/2, pi/2] (ConfigError otherwise, on construction and on "
                          "assignment).")
      .def(py::init([](double roll, double pitch, double yaw) {
             return EulerAngles{checked_angle(roll, "roll_rad", false), checked_angle(pitch, "pitch_rad", true),
                                checked_angle(yaw, "yaw_rad", false)};
           }),
           py::kw_only(), py::arg("roll_rad") = 0.0, py::arg("pitch_rad") = 0.0, py::arg("yaw_rad") = 0.0)
      .def_property("roll_rad", [](const EulerAngles& e) { return e.roll; },
                    [](EulerAngles& e, double v) { e.roll = checked_angle(v, "roll_rad", false); },
                    "roll, about the final x axis (rad)")
      .def_property("pitch_rad", [](const EulerAngles& e) { return e.pitch; },
                    [](EulerAngles& e, double v) { e.pitch = checked_angle(v, "pitch_rad", true); },
                    "pitch, about the intermediate y axis (rad), in [-pi/2, pi/2]")
      .def_property("yaw_rad", [](const EulerAngles& e) { return e.yaw; },
                    [](EulerAngles& e, double v) { e.yaw = checked_angle(v, "yaw_rad", false); },
                    "yaw, about the NED z axis (rad)")
      .def("__repr__", [](const EulerAngles& e) {
        return fmt::format("EulerAngles(roll_rad={}, pitch_rad={}, yaw_rad={})", e.roll, e.pitch, e.yaw);
      });

  py::class_<AirData>(m, "AirData", "Airspeed (m/s), angle of attack and sideslip (rad) (uavdyn::AirData).")
      .def_readonly("airspeed_mps", &AirData::airspeed, "V_a = |v_AB_B| (m/s)")
      .def_readonly("alpha_rad", &AirData::alpha, "angle of attack atan2(w_r, u_r) (rad)")
      .def_readonly("beta_rad", &AirData::beta, "sideslip asin(v_r / V_a) (rad)")
      .def("__repr__", [](const AirData& a) {
        return fmt::format("AirData(airspeed_mps={}, alpha_rad={}, beta_rad={})", a.airspeed, a.alpha, a.beta);
      });

  using FC = FlightCondition;
  py::class_<FC>(m, "FlightCondition",
                 "Derived quantities of a state at one time (uavdyn::FlightCondition), SI units and "
                 "rad; frames in the names (docs/notation.md). Vectors are new (3,) arrays.")
      .def_readonly("t_s", &FC::t, "time (s)")
      .def_property_readonly("lat_rad", [](const FC& f) { return f.geo.lat; }, "geodetic latitude (rad)")
      .def_property_readonly("lon_rad", [](const FC& f) { return f.geo.lon; }, "longitude (rad)")
      .def_property_readonly("h_m", [](const FC& f) { return f.geo.h; }, "height above the ellipsoid (m)")
      .def_property_readonly("p_NoBo_N_m", [](const FC& f) { return vec3(f.p_NoBo_N); },
                             "position from the scenario origin No, NED at No (m)")
      .def_property_readonly("R_NB", [](const FC& f) { return mat3(f.R_NB); },
                             "attitude of B relative to the local NED at Bo (3, 3)")
      .def_property_readonly("v_B_mps", [](const FC& f) { return vec3(f.v_B); },
                             "velocity relative to the Earth, in B (m/s)")
      .def_property_readonly("v_NB_N_mps", [](const FC& f) { return vec3(f.v_NB_N); },
                             "ground velocity in the local NED (m/s)")
      .def_property_readonly("w_IB_B_radps", [](const FC& f) { return vec3(f.w_IB_B); },
                             "body rates relative to inertial space, in B (rad/s)")
      .def_property_readonly("w_NB_B_radps", [](const FC& f) { return vec3(f.w_NB_B); },
                             "body rates relative to the local NED, in B (rad/s)")
      .def_property_readonly("w_AB_B_radps", [](const FC& f) { return vec3(f.w_AB_B); },
                             "body rates relative to the air mass, in B (rad/s)")
      .def_property_readonly("v_NA_N_mps", [](const FC& f) { return vec3(f.v_NA_N); },
                             "wind: velocity of the air mass in the local NED (m/s)")
      .def_property_readonly("v_AB_B_mps", [](const FC& f) { return vec3(f.v_AB_B); },
                             "air-relative velocity in B (m/s)")
      .def_readonly("air", &FC::air, "airspeed, alpha, beta (AirData)")
      .def_property_readonly("airspeed_mps", [](const FC& f) { return f.air.airspeed; }, "airspeed (m/s)")
      .def_property_readonly("alpha_rad", [](const FC& f) { return f.air.alpha; }, "angle of attack (rad)")
      .def_property_readonly("beta_rad", [](const FC& f) { return f.air.beta; }, "sideslip (rad)")
      .def_readonly("qbar_pa", &FC::qbar, "dynamic pressure rho V_a^2 / 2 (Pa)")
      .def_readonly("mach", &FC::mach, "Mach number V_a / a (-)")
      .def_property_readonly("temperature_K", [](const FC& f) { return f.atmosphere.temperature; },
                             "air temperature (K)")
      .def_property_readonly("pressure_pa", [](const FC& f) { return f.atmosphere.pressure; },
                             "static pressure (Pa)")
      .def_property_readonly("density_kgpm3", [](const FC& f) { return f.atmosphere.density; },
                             "air density (kg/m^3)")
      .def_property_readonly("speed_of_sound_mps", [](const FC& f) { return f.atmosphere.speed_of_sound; },
                             "speed of sound (m/s)")
      .def_property_readonly("gravity_mps2", [](const FC& f) { return vec3(f.gravity); },
                             "gravity in N (flat Earth) or gravitation in E (round Earth) (m/s^2)")
      .def_readonly("local_gravity_mps2", &FC::local_gravity, "magnitude of the local gravity (m/s^2)")
      .def_readonly("deflections", &FC::deflections,
                    "effective control deflections (Deflections) with the controls of the last step")
      .def("calc_euler", [](const FC& f) { return calc_euler_from_R_NB(f.R_NB); },
           "3-2-1 Euler angles of R_NB (EulerAngles, rad), with the gimbal-lock rule of "
           "uavdyn.quaternion_to_euler.")
      .def("__repr__", [](const FC& f) {
        return fmt::format("FlightCondition(t_s={}, h_m={}, airspeed_mps={}, alpha_rad={}, beta_rad={})", f.t,
                           f.geo.h, f.air.airspeed, f.air.alpha, f.air.beta);
      });
}

}  // namespace uavdyn::python
