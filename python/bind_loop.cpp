// loop: the parts of the closed loop (uavdyn/loop/flight_loop.hpp) one by one, for a loop closed
// in Python around a Stepper: the autopilot of a scenario (uavdyn/autopilot/autopilot.hpp) with its
// gains given or designed at the scenario's trim as `uavdyn sim` designs them
// (assembly/scenario_flight.hpp), the guidance of its mission (uavdyn/guidance/guidance.hpp), and
// their value types. Stepper.navigation() (bind_sim.cpp) gives their inputs from the true state.
//
// Names: the C++ members with their unit (CONVENTIONS: Units): AutopilotInput::h is `h_m`,
// AutopilotCommands::height `height_m`, angles `_rad`, rates `_radps`, speeds `_mps`. Every value
// is checked where it is written (constructor or assignment): ConfigError naming it.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "record_dict.hpp"
#include "uavdyn/assembly/scenario_flight.hpp"
#include "uavdyn/autopilot/autopilot.hpp"
#include "uavdyn/autopilot/design.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/guidance/guidance.hpp"
#include "uavdyn/io/scenario.hpp"

namespace uavdyn::python {

namespace {

/// `v` when finite; else ConfigError "<type>.<name> = nan: must be finite".
double finite(double v, const char* type, const char* name) {
  if (!std::isfinite(v)) {
    throw ConfigError(fmt::format("{}.{} = {}: must be finite", type, name, v));
  }
  return v;
}

/// A (3,) array of finite values as a Vec3; else ConfigError naming `<type>.<name>`.
Vec3 finite_vec3(const Array& a, const char* type, const char* name) {
  const std::string full = fmt::format("{}.{}", type, name);
  if (a.ndim() != 1 || a.shape(0) != 3) {
    std::string shape;
    for (py::ssize_t i = 0; i < a.ndim(); ++i) {
      if (i > 0) {
        shape += ", ";
      }
      shape += std::to_string(a.shape(i));  // (with "a" + std::string, GCC 12 warns falsely at the LTO link)
    }
    throw ConfigError(fmt::format("{}: must have shape (3,), got ({}{})", full, shape, a.ndim() == 1 ? "," : ""));
  }
  const double* p = a.data();
  const Vec3 v(p[0], p[1], p[2]);
  if (!v.allFinite()) {
    throw ConfigError(fmt::format("{} = [{}, {}, {}]: must be finite", full, v.x(), v.y(), v.z()));
  }
  return v;
}

py::array_t<double> vec3_array(const Vec3& v) {
  py::array_t<double> a = new_array({3});
  double* p = a.mutable_data();
  p[0] = v.x();
  p[1] = v.y();
  p[2] = v.z();
  return a;
}

/// The log columns of a part (Autopilot, Guidance) as a dict in their order.
template <class Part>
py::dict outputs_dict(const Part& part) {
  const std::vector<std::string> names = part.output_names();
  std::vector<double> values(names.size());
  part.calc_outputs(values.data());
  py::dict d;
  for (std::size_t i = 0; i < names.size(); ++i) {
    d[py::str(names[i])] = values[i];
  }
  return d;
}

/// The autopilot of a scenario, with the params and the design that ScenarioFlight gives it.
class ScenarioAutopilot {
 public:
  explicit ScenarioAutopilot(const Scenario& scenario) : ScenarioAutopilot(designed(scenario)) {}

  double period() const { return autopilot_.period(); }
  double rate_hz() const { return autopilot_.params().rate_hz; }
  void reset(const AutopilotInput& in, const Controls& trim) {
    trim_ = trim;
    autopilot_.reset(in, trim);
  }
  Controls update(const AutopilotInput& in, const AutopilotCommands& cmd) {
    Controls u = trim_;
    autopilot_.update(in, cmd, u);
    return u;
  }
  py::dict outputs() const { return outputs_dict(autopilot_); }
  std::vector<std::string> output_names() const { return autopilot_.output_names(); }
  py::dict gains() const {
    // The design record's names for the gains (roll_kp, ..., yaw_damper_tau_s), so that given and
    // designed gains read alike: a design record holding only these gains.
    AutopilotDesign only_gains;
    only_gains.gains = autopilot_.params().gains;
    return to_dict(to_record(only_gains))["gains"].cast<py::dict>();
  }
  py::object design() const {
    if (!design_) {
      return py::none();
    }
    return to_dict(to_record(*design_));
  }
  const char* lateral() const {
    return autopilot_.params().lateral == AutopilotLateral::sideslip ? "sideslip" : "yaw_damper";
  }

 private:
  struct Designed {
    AutopilotParams params;
    std::optional<AutopilotDesign> design;
  };

  explicit ScenarioAutopilot(Designed d) : autopilot_(d.params), design_(std::move(d.design)) {}

  /// ScenarioFlight's autopilot params (the gains given, or designed at the start's trim).
  static Designed designed(const Scenario& scenario) {
    if (!scenario.loop.autopilot) {
      throw ConfigError(scenario.file +
                        ": autopilot: the scenario has no autopilot section (docs/scenario_format.md, "
                        "\"autopilot\")");
    }
    py::gil_scoped_release nogil;  // the model, the trim and the design take a while
    const ScenarioFlight flight(scenario);
    return Designed{flight.autopilot_params(), flight.autopilot_design()};
  }

  Autopilot autopilot_;
  std::optional<AutopilotDesign> design_;
  Controls trim_;
};

/// The guidance of a scenario's mission.
class ScenarioGuidance {
 public:
  explicit ScenarioGuidance(const Scenario& scenario) : guidance_(mission_of(scenario)) {}

  void reset(const GuidanceInput& in) { guidance_.reset(in); }
  GuidanceOutput update(const GuidanceInput& in) {
    GuidanceOutput out;
    guidance_.update(in, out);
    return out;
  }
  py::dict outputs() const { return outputs_dict(guidance_); }
  std::vector<std::string> output_names() const { return guidance_.output_names(); }
  py::array_t<double> waypoints() const {
    const std::vector<Waypoint>& w = guidance_.params().waypoints;
    py::array_t<double> a = new_array({static_cast<py::ssize_t>(w.size()), 3});
    double* p = a.mutable_data();
    for (const Waypoint& wp : w) {
      *p++ = wp.p_N.x();
      *p++ = wp.p_N.y();
      *p++ = wp.p_N.z();
    }
    return a;
  }
  double turn_radius() const { return guidance_.params().calc_turn_radius(); }
  double origin_height() const { return guidance_.params().origin_height; }

 private:
  static const MissionParams& mission_of(const Scenario& scenario) {
    if (!scenario.loop.mission) {
      throw ConfigError(scenario.file +
                        ": mission: the scenario has no mission section (docs/scenario_format.md, "
                        "\"mission\")");
    }
    return *scenario.loop.mission;
  }

  Guidance guidance_;
};

constexpr const char* kAI = "AutopilotInput";
constexpr const char* kAC = "AutopilotCommands";
constexpr const char* kGI = "GuidanceInput";

}  // namespace

void bind_loop(py::module_& m) {
  py::class_<AutopilotInput>(m, "AutopilotInput",
                             "What the autopilot measures (uavdyn::AutopilotInput): time (s), 3-2-1 Euler angles "
                             "and course (rad), body rates relative to inertial space in B (rad/s), height above "
                             "the ellipsoid (m), airspeed and ground speed (m/s), sideslip (rad), climb rate (m/s, "
                             "read by TECS). Every value "
                             "must be finite: ConfigError otherwise, on construction and on assignment. "
                             "Stepper.navigation() makes one from the true state.")
      .def(py::init([](double t, double phi, double theta, double psi, double chi, double p, double q, double r,
                       double h, double airspeed, double beta, double groundspeed, double h_dot) {
             AutopilotInput in;
             in.t = finite(t, kAI, "t_s");
             in.phi = finite(phi, kAI, "phi_rad");
             in.theta = finite(theta, kAI, "theta_rad");
             in.psi = finite(psi, kAI, "psi_rad");
             in.chi = finite(chi, kAI, "chi_rad");
             in.p = finite(p, kAI, "p_radps");
             in.q = finite(q, kAI, "q_radps");
             in.r = finite(r, kAI, "r_radps");
             in.h = finite(h, kAI, "h_m");
             in.airspeed = finite(airspeed, kAI, "airspeed_mps");
             in.beta = finite(beta, kAI, "beta_rad");
             in.groundspeed = finite(groundspeed, kAI, "groundspeed_mps");
             in.h_dot = finite(h_dot, kAI, "h_dot_mps");
             return in;
           }),
           py::kw_only(), py::arg("t_s") = 0.0, py::arg("phi_rad") = 0.0, py::arg("theta_rad") = 0.0,
           py::arg("psi_rad") = 0.0, py::arg("chi_rad") = 0.0, py::arg("p_radps") = 0.0, py::arg("q_radps") = 0.0,
           py::arg("r_radps") = 0.0, py::arg("h_m") = 0.0, py::arg("airspeed_mps") = 0.0, py::arg("beta_rad") = 0.0,
           py::arg("groundspeed_mps") = 0.0, py::arg("h_dot_mps") = 0.0)
#define UAVDYN_FIELD(member, name, doc)                       \
  def_property(                                               \
      name, [](const AutopilotInput& s) { return s.member; }, \
      [](AutopilotInput& s, double v) { s.member = finite(v, kAI, name); }, doc)
      .UAVDYN_FIELD(t, "t_s", "time of the measurement (s)")
      .UAVDYN_FIELD(phi, "phi_rad", "roll (rad)")
      .UAVDYN_FIELD(theta, "theta_rad", "pitch (rad)")
      .UAVDYN_FIELD(psi, "psi_rad", "heading, the yaw angle (rad)")
      .UAVDYN_FIELD(chi, "chi_rad", "course over ground, atan2(v_E, v_N) (rad)")
      .UAVDYN_FIELD(p, "p_radps", "roll rate, w_IB_B x (rad/s)")
      .UAVDYN_FIELD(q, "q_radps", "pitch rate, w_IB_B y (rad/s)")
      .UAVDYN_FIELD(r, "r_radps", "yaw rate, w_IB_B z (rad/s)")
      .UAVDYN_FIELD(h, "h_m", "height above the ellipsoid (m)")
      .UAVDYN_FIELD(airspeed, "airspeed_mps", "airspeed V_a (m/s)")
      .UAVDYN_FIELD(beta, "beta_rad", "sideslip (rad); read by the sideslip loop only")
      .UAVDYN_FIELD(groundspeed, "groundspeed_mps", "horizontal ground speed V_g (m/s)")
      .UAVDYN_FIELD(h_dot, "h_dot_mps", "climb rate dh/dt = -v_down (m/s); read by TECS only")
#undef UAVDYN_FIELD
      .def("__repr__", [](const AutopilotInput& s) {
        return fmt::format("AutopilotInput(t_s={}, phi_rad={}, theta_rad={}, chi_rad={}, h_m={}, airspeed_mps={})", s.t,
                           s.phi, s.theta, s.chi, s.h, s.airspeed);
      });

  py::class_<AutopilotCommands>(m, "AutopilotCommands",
                                "What the autopilot is asked to hold (uavdyn::AutopilotCommands): course (rad, "
                                "from north, clockwise), height above the ellipsoid (m), airspeed (m/s) and a "
                                "roll feed-forward added to the course loop's output (rad). Every value must be "
                                "finite: ConfigError otherwise, on construction and on assignment. "
                                "GuidanceOutput.commands() makes one from the guidance.")
      .def(py::init([](double course, double height, double airspeed, double roll_ff) {
             return AutopilotCommands{finite(course, kAC, "course_rad"), finite(height, kAC, "height_m"),
                                      finite(airspeed, kAC, "airspeed_mps"), finite(roll_ff, kAC, "roll_ff_rad")};
           }),
           py::kw_only(), py::arg("course_rad") = 0.0, py::arg("height_m") = 0.0, py::arg("airspeed_mps") = 0.0,
           py::arg("roll_ff_rad") = 0.0)
#define UAVDYN_FIELD(member, name, doc)                          \
  def_property(                                                  \
      name, [](const AutopilotCommands& s) { return s.member; }, \
      [](AutopilotCommands& s, double v) { s.member = finite(v, kAC, name); }, doc)
      .UAVDYN_FIELD(course, "course_rad", "commanded course chi_c (rad)")
      .UAVDYN_FIELD(height, "height_m", "commanded height h_c above the ellipsoid (m)")
      .UAVDYN_FIELD(airspeed, "airspeed_mps", "commanded airspeed Va_c (m/s)")
      .UAVDYN_FIELD(roll_ff, "roll_ff_rad", "roll feed-forward (rad), e.g. on an orbit")
#undef UAVDYN_FIELD
      .def("__repr__", [](const AutopilotCommands& c) {
        return fmt::format("AutopilotCommands(course_rad={}, height_m={}, airspeed_mps={}, roll_ff_rad={})", c.course,
                           c.height, c.airspeed, c.roll_ff);
      });

  py::class_<GuidanceInput>(m, "GuidanceInput",
                            "Where the aircraft is, for the guidance (uavdyn::GuidanceInput): time (s), position "
                            "from the scenario's origin No in NED (m), course (rad), ground speed and airspeed "
                            "(m/s), wind in NED (m/s; used only when the mission knows it). Every value must be "
                            "finite: ConfigError otherwise, on construction and on assignment. "
                            "Stepper.navigation() makes one from the true state.")
      .def(py::init([](double t, const std::optional<Array>& p_N, double chi, double groundspeed, double airspeed,
                       const std::optional<Array>& wind_N) {
             GuidanceInput in;
             in.t = finite(t, kGI, "t_s");
             in.p_N = p_N ? finite_vec3(*p_N, kGI, "p_N_m") : Vec3::Zero();
             in.chi = finite(chi, kGI, "chi_rad");
             in.groundspeed = finite(groundspeed, kGI, "groundspeed_mps");
             in.airspeed = finite(airspeed, kGI, "airspeed_mps");
             in.wind_N = wind_N ? finite_vec3(*wind_N, kGI, "wind_N_mps") : Vec3::Zero();
             return in;
           }),
           py::kw_only(), py::arg("t_s") = 0.0, py::arg("p_N_m") = py::none(), py::arg("chi_rad") = 0.0,
           py::arg("groundspeed_mps") = 0.0, py::arg("airspeed_mps") = 0.0, py::arg("wind_N_mps") = py::none(),
           "GuidanceInput(*, t_s=0, p_N_m=None, chi_rad=0, groundspeed_mps=0, airspeed_mps=0, wind_N_mps=None); "
           "None: zeros")
#define UAVDYN_FIELD(member, name, doc)                      \
  def_property(                                              \
      name, [](const GuidanceInput& s) { return s.member; }, \
      [](GuidanceInput& s, double v) { s.member = finite(v, kGI, name); }, doc)
      .UAVDYN_FIELD(t, "t_s", "time (s)")
      .UAVDYN_FIELD(chi, "chi_rad", "course over ground (rad)")
      .UAVDYN_FIELD(groundspeed, "groundspeed_mps", "horizontal ground speed (m/s)")
      .UAVDYN_FIELD(airspeed, "airspeed_mps", "airspeed (m/s)")
#undef UAVDYN_FIELD
      .def_property(
          "p_N_m", [](const GuidanceInput& s) { return vec3_array(s.p_N); },
          [](GuidanceInput& s, const Array& v) { s.p_N = finite_vec3(v, kGI, "p_N_m"); },
          "position of Bo from the origin No, NED (m), a new (3,) array (assign a whole array to change it)")
      .def_property(
          "wind_N_mps", [](const GuidanceInput& s) { return vec3_array(s.wind_N); },
          [](GuidanceInput& s, const Array& v) { s.wind_N = finite_vec3(v, kGI, "wind_N_mps"); },
          "wind, the air mass's velocity in NED (m/s), a new (3,) array")
      .def("__repr__", [](const GuidanceInput& s) {
        return fmt::format("GuidanceInput(t_s={}, p_N_m=[{}, {}, {}], chi_rad={}, groundspeed_mps={})", s.t, s.p_N.x(),
                           s.p_N.y(), s.p_N.z(), s.chi, s.groundspeed);
      });

  py::class_<GuidanceOutput>(m, "GuidanceOutput",
                             "The commands and path errors of one guidance update (uavdyn::GuidanceOutput), "
                             "read-only.")
      .def_readonly("course_rad", &GuidanceOutput::course, "commanded course chi_c (rad)")
      .def_readonly("height_m", &GuidanceOutput::height, "commanded height h_c above the ellipsoid (m)")
      .def_readonly("airspeed_mps", &GuidanceOutput::airspeed, "commanded airspeed Va_c (m/s)")
      .def_readonly("roll_ff_rad", &GuidanceOutput::roll_ff, "roll feed-forward on an orbit (rad)")
      .def_readonly("cross_track_m", &GuidanceOutput::cross_track,
                    "signed lateral distance from the path (m): e_py on a line, d - rho on an orbit")
      .def_readonly("altitude_error_m", &GuidanceOutput::altitude_error, "h - h_c (m)")
      .def_readonly("leg", &GuidanceOutput::leg,
                    "active leg (from waypoint leg to leg + 1); the number of legs while loitering")
      .def_readonly("segment", &GuidanceOutput::segment, "0 line, 1 orbit, 2 command schedule")
      .def(
          "commands",
          [](const GuidanceOutput& g) {
            return AutopilotCommands{g.course, g.height, g.airspeed, g.roll_ff};
          },
          "The autopilot's commands: AutopilotCommands(course_rad, height_m, airspeed_mps, roll_ff_rad) of this "
          "output (as the scenario's loop passes them).")
      .def("__repr__", [](const GuidanceOutput& g) {
        return fmt::format(
            "GuidanceOutput(course_rad={}, height_m={}, airspeed_mps={}, cross_track_m={}, leg={}, "
            "segment={})",
            g.course, g.height, g.airspeed, g.cross_track, g.leg, g.segment);
      });

  py::class_<ScenarioAutopilot>(
      m, "Autopilot",
      "The successive-loop-closure autopilot of a scenario (uavdyn::Autopilot; docs/models.md, \"Autopilot\"), "
      "with its gains given in the file or designed at the scenario's trim exactly as `uavdyn sim` designs them. "
      "Call reset() at engagement, then update() at each sample (every period_s) and hold its controls until the "
      "next (zero-order hold).")
      .def(py::init<const Scenario&>(), py::arg("scenario"),
           "Builds the scenario's model and start (the trim, the RK4 step check) and the autopilot of its "
           "`autopilot` section. ConfigError: no autopilot section, a trim that does not converge, a design "
           "that fails (ScenarioFlight's messages).")
      .def_property_readonly("period_s", &ScenarioAutopilot::period, "sample period 1 / rate_hz (s)")
      .def_property_readonly("rate_hz", &ScenarioAutopilot::rate_hz, "sample rate (Hz), key autopilot.rate_hz")
      .def_property_readonly("lateral", &ScenarioAutopilot::lateral, "the rudder's loop: 'yaw_damper' or 'sideslip'")
      .def("reset", &ScenarioAutopilot::reset, py::arg("inputs"), py::arg("trim"),
           "Restarts the integrators and the altitude state machine at `inputs` (AutopilotInput) with the "
           "trim controls `trim` (Controls): the outputs start at the trim, no jump at engagement.")
      .def("update", &ScenarioAutopilot::update, py::arg("inputs"), py::arg("commands"),
           "One sample: the Controls to hold until the next sample, from the measurements `inputs` "
           "(AutopilotInput) and the commands (AutopilotCommands). The flaps are the trim's.")
      .def("outputs", &ScenarioAutopilot::outputs,
           "The log columns after the last update, as a dict: phi_c_deg, theta_c_deg, chi_c_deg, h_c_m, "
           "airspeed_c_mps, altitude_zone (0 take-off, 1 climb, 2 hold, 3 descend).")
      .def_property_readonly("output_names", &ScenarioAutopilot::output_names, "names of outputs(), in order")
      .def_property_readonly("gains", &ScenarioAutopilot::gains,
                             "the gains in use, a dict: roll_kp, roll_ki, roll_kd, course_kp, ..., yaw_damper_kr, "
                             "yaw_damper_tau_s, ..., airspeed_throttle_ki (SI, rad)")
      .def_property_readonly("design", &ScenarioAutopilot::design,
                             "the design record (as `uavdyn autopilot --json`: airspeed_mps, gravity_mps2, "
                             "K_theta_DC, sideslip_designed, gains, loops) when the gains were designed, else None");

  py::class_<ScenarioGuidance>(
      m, "Guidance",
      "The guidance of a scenario's mission (uavdyn::Guidance; docs/models.md, \"Guidance\"): the path manager "
      "along the waypoints (fillets or Dubins paths, loiter at the last) and the vector-field path follower, or "
      "the mission's command schedule. Call reset() at the start, then update() at each sample.")
      .def(py::init<const Scenario&>(), py::arg("scenario"),
           "The guidance of the scenario's `mission` section. ConfigError when it has none.")
      .def("reset", &ScenarioGuidance::reset, py::arg("inputs"),
           "Restarts at the first leg, from where the aircraft is (GuidanceInput).")
      .def("update", &ScenarioGuidance::update, py::arg("inputs"),
           "One update from where the aircraft is (GuidanceInput): the path manager's switch, then the "
           "commands and path errors (GuidanceOutput).")
      .def("outputs", &ScenarioGuidance::outputs,
           "The log columns after the last update, as a dict: cross_track_m, altitude_error_m, leg, segment, "
           "phase.")
      .def_property_readonly("output_names", &ScenarioGuidance::output_names, "names of outputs(), in order")
      .def_property_readonly("waypoints_ned_m", &ScenarioGuidance::waypoints,
                             "the waypoints from the origin No in NED (m), a new (N, 3) array; (0, 3) for a "
                             "command schedule")
      .def_property_readonly("turn_radius_m", &ScenarioGuidance::turn_radius,
                             "turn radius of fillets and Dubins paths (m)")
      .def_property_readonly("origin_height_m", &ScenarioGuidance::origin_height,
                             "height of the origin No above the ellipsoid (m): h_c = origin_height_m - down");
}

}  // namespace uavdyn::python
