#pragma once
/// @file
/// A control law written in DAVE-ML (ANSI/AIAA S-119) flown as a controller in the loop
/// (sim/controller.hpp): the NESC F-16's F16_control.dml (stability augmentation, LQR on the
/// deviations from trim) and F16_gnc.dml (the same with the altitude, airspeed and course
/// autopilot and the circling guidance of cases 15 and 16).
///
/// The model is a static map from its inputs (flight condition feedback, pilot controls, mode
/// switches, commands, trim values) to its outputs (surface and power-lever commands). The
/// controller samples it at every update (the simulator calls it at the start of every RK4 step:
/// a discrete controller at the integration rate, its commands held over the step) and holds its
/// outputs between samples when `period_s` is longer. The inputs are matched by their S-119
/// standard names, without regard to case (table in docs/models.md, "DAVE-ML controllers");
/// values of other inputs (the mode switches, the trim values) are set, and the commands follow
/// a schedule of steps. Units are converted at the boundary (daveml/units.hpp). update() looks
/// nothing up by name and allocates nothing.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "uavdyn/dynamics/initial_condition.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/daveml/model.hpp"
#include "uavdyn/sim/controller.hpp"

namespace uavdyn {

/// A feedback quantity of a DAVE-ML control law (SI at uavdyn's side).
enum class DavemlFeedback : std::uint8_t {
  none,      ///< not fed (keeps its default or its set value)
  h,         ///< height above the ellipsoid (m); altitudeMsl
  airspeed,  ///< true airspeed (m/s); trueAirspeed
  keas,      ///< equivalent airspeed Va sqrt(rho / 1.225 kg/m^3) (m/s); equivalentAirspeed
  alpha,
  beta,  ///< (rad); angleOfAttack, angleOfSideslip
  roll,
  pitch,
  yaw,  ///< 3-2-1 Euler angles of R_NB (rad); eulerAngle_Roll / _Pitch / _Yaw
  p,
  q,
  r,  ///< body rates relative to inertial space, w_IB_B (rad/s); bodyAngularRate_Roll / ...
  lat,
  lon,   ///< geodetic latitude, longitude (rad); geLatitude, geLongitude
  mach,  ///< (-); mach
  /// Cross-track distance (m) to a course line: y = -sin(chi) north + cos(chi) east of
  /// fc.p_NoBo_N (positive right of the line through the NED origin at course chi =
  /// DavemlControllerParams::track_course), less the commanded offset of the line to the right;
  /// fed to the input DavemlControllerParams::track_input (not matched by name).
  cross_track,
};
/// Number of DavemlFeedback enumerators.
inline constexpr int kDavemlFeedbackCount = 16;

/// The S-119 standard name that a feedback is matched to ("" for none).
std::string_view standard_name(DavemlFeedback f);

/// One step of a command: from time t_s on, the input `variable` holds `value` (file units), or,
/// with `change`, its value at t = 0 (its set value or default) plus `value`.
struct DavemlCommandStep {
  double t_s = 0.0;
  std::string variable;
  double value = 0.0;
  bool change = false;
};

/// Throws ConfigError "<where> '<var>': <rule>" unless `var` (varID or name) is an input of
/// `program` that no feedback feeds and `value` is finite: the rule of every set or commanded value.
void check_settable_input(const daveml::Program& program, const std::string& var, double value,
                          const std::string& where);

/// Parameters of a DAVE-ML controller.
struct DavemlControllerParams {
  std::shared_ptr<const DavemlModel> model;  ///< the control law (required)
  /// Values of inputs held constant (file units): mode switches, trim values, initial commands.
  std::vector<std::pair<std::string, double>> set;
  /// Steps of inputs over time (file units), e.g. altitudeMslCommand +100 ft at 5 s.
  std::vector<DavemlCommandStep> commands;
  /// Sample period (s): 0 samples at every update (every integration step).
  double period_s = 0.0;
  /// The input fed with the cross-track distance (e.g. "lateralDeviationError"), or "" for none.
  std::string track_input;
  /// Course of the line of the cross-track distance (rad, from north, through the NED origin).
  double track_course = 0.0;
  /// Steps of the line's offset to the right (t_s, m): the distance fed is y - offset.
  std::vector<std::pair<double, double>> track_offsets;
  /// The controls before the first update (initial_controls(): what the first sample and the
  /// reset's flight condition carry), e.g. a trim's commands.
  Controls initial_controls;

  /// Throws ConfigError naming `prefix`: a model is required; each set or commanded name is an
  /// input of the model (did-you-mean) that no feedback feeds; times finite and >= 0 and not
  /// decreasing per variable; values finite; period finite and >= 0.
  void validate(const std::string& prefix = "controller") const;
};

/// The controller. Outputs matched by standard name: elevatorDeflection, aileronDeflection,
/// rudderDeflection (to Controls' rad, same signs) and powerLeverAngle (pct, to the throttle
/// 0..1: 100 pct = 1). Every input must be fed, set, commanded or have a default (ConfigError).
class DavemlController final : public Controller {
 public:
  explicit DavemlController(const DavemlControllerParams& params);

  Controls initial_controls() const override { return initial_; }
  void reset(const ControllerInput& in) override;
  void update(const ControllerInput& in, Controls& u) override;

  /// The controls of the law at (t, fc) with no state kept: for the trim, and for tests.
  Controls calc_controls(double t, const FlightCondition& fc);
  /// Changes a set value (file units) by slot, e.g. a trim variable found with find_input.
  void set_input(int slot, double value);
  /// The slot of an input by varID or name; throws ConfigError with a did-you-mean.
  int find_input(const std::string& id_or_name) const;
  /// The value of a variable after the last evaluation (file units).
  double value(int slot) const { return data_.values[static_cast<std::size_t>(slot)]; }

  int output_count() const override { return 0; }

 private:
  struct Feed {
    int slot;
    DavemlFeedback f;
    double inv_scale, offset;
  };
  struct Out {
    int slot;
    int control;  // 0 elevator, 1 aileron, 2 rudder, 3 throttle
    double scale;
  };
  struct Step {
    double t;
    int slot;
    double value;
  };
  void feed(double t, const FlightCondition& fc);
  Controls read_outputs() const;

  std::shared_ptr<const DavemlModel> model_;
  daveml::ProgramData data_;
  std::vector<double> base_;  // values after the set inputs (restored at reset)
  std::vector<Feed> feeds_;
  std::vector<Out> outs_;
  std::vector<Step> steps_;                               // sorted by time
  std::vector<std::pair<double, double>> track_offsets_;  // sorted by time
  double track_sin_ = 0.0, track_cos_ = 1.0;
  double period_ = 0.0;
  double next_sample_ = 0.0;
  Controls held_, initial_;
};

/// Trim of a DAVE-ML control law's own trim variables (the F-16's trimmedPilotControl_throttle
/// and trimmedPilotControl_long, with its SAS and autopilot off) for a given flight: the pitch
/// angle and the two trim inputs that make u_dot, w_dot and q_dot zero (the longitudinal trim
/// of the NESC tools: position, NED velocity, roll, yaw and the body rates relative to the local
/// NED as in `ic`; the lateral accelerations are what they are). Newton's method with a
/// central-difference Jacobian. Never throws for a numerical outcome.
struct DavemlTrimResult {
  bool converged = false;
  std::string message;                ///< "trimmed" or why not
  double pitch = 0.0;                 ///< (rad)
  double trim_a = 0.0, trim_b = 0.0;  ///< the two trim inputs (file units)
  Controls controls;                  ///< the law's commands at the trim
  StateVector state;                  ///< the trimmed state
  double residual_norm = 0.0;         ///< max |u_dot|, |w_dot| (m/s^2), |q_dot| (rad/s^2)
  int iterations = 0;
};
DavemlTrimResult trim_daveml(const Model& model, DavemlController& law, const InitialCondition& ic, int slot_a,
                             int slot_b, double tolerance = 1e-10, int max_iterations = 50);

}  // namespace uavdyn
