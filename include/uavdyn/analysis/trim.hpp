#pragma once
/// @file
/// Trim: the steady flight of Beard & McLain (airspeed, flight-path angle and turn radius, at a
/// yaw and a height), solved as one nonlinear system for all the unknowns at once with
/// Levenberg-Marquardt. Custom trims choose which variables are free and which are held.
/// docs/models.md, "Trim".
///
/// Analysis, not dynamics: a trim that does not work out returns converged = false with the
/// reason in words; it never throws for numerical reasons (CONVENTIONS, "Errors").
#include <array>
#include <limits>
#include <string>
#include <string_view>
#include <vector>
#include "uavdyn/vocabulary/controls.hpp"
#include "uavdyn/dynamics/model.hpp"
#include "uavdyn/vocabulary/state_vector.hpp"

namespace uavdyn {

/// The variables of a trim. Each is either free (solved for) or held at its value.
enum class TrimVariable : int {
  airspeed,  ///< Va relative to the air mass (m/s)
  gamma,     ///< air-mass-relative flight-path angle (rad), positive climbing
  alpha,     ///< angle of attack (rad)
  beta,      ///< sideslip (rad)
  roll,      ///< bank (roll) angle of R_NB (rad)
  elevator,  ///< command (rad)
  aileron,   ///< command (rad)
  rudder,    ///< command (rad)
  throttle,  ///< command (0..1)
  flaps,     ///< command (rad)
};
inline constexpr int kTrimVariableCount = 10;

/// Name with unit, as in JSON and Python: "airspeed_mps", "gamma_rad", ..., "throttle", "flaps_rad".
std::string_view trim_variable_name(TrimVariable v);

/// Which of roll and sideslip is held in a steady trim.
enum class TrimHold {
  automatic,  ///< straight flight: wings level (roll = 0, sideslip free); a turn: coordinated (beta = 0, roll free)
  roll,       ///< roll held at its value, sideslip free
  sideslip,   ///< sideslip held at its value, roll free
};

/// What to trim for. steady() gives Beard & McLain's trim; hold() and release() make custom ones.
/// The equations are the 6 rigid-body accelerations (u, v, w, p, q, r dots), so exactly 6
/// variables must be free; the extra states (actuators, rotor speeds) are settled at their steady
/// values for each iterate (Model::settle_extra_states) and their derivatives are reported.
struct TrimSpec {
  /// Held values, or the initial guesses of the free variables (SI, rad).
  std::array<double, kTrimVariableCount> value{};
  std::array<bool, kTrimVariableCount> free{};
  /// Turn radius (m) relative to the air mass: > 0 turns right, < 0 left, infinite for straight
  /// flight. |radius| must exceed the airspeed's turn limit (it is checked by the solution).
  double radius = std::numeric_limits<double>::infinity();
  /// Height h of Bo above the ellipsoid (m) (flat Earth: the origin's height minus the down
  /// position); `h_m` at the boundaries.
  double h = 100.0;
  /// Yaw (rad), the Euler angle of R_NB relative to the local NED (not the course); `yaw_rad` at
  /// the boundaries.
  double yaw = 0.0;

  /// Beard & McLain's trim: airspeed (m/s), gamma (rad) and radius (m) held; alpha, the free one
  /// of roll and sideslip (see TrimHold), elevator, aileron, rudder and throttle free; flaps held at 0.
  static TrimSpec steady(double airspeed, double gamma = 0.0,
                         double radius = std::numeric_limits<double>::infinity(), TrimHold hold = TrimHold::automatic);
  /// Holds v at `held_value`.
  void hold(TrimVariable v, double held_value);
  /// Frees v, with `guess` as its initial value.
  void release(TrimVariable v, double guess);
  double get(TrimVariable v) const { return value[static_cast<int>(v)]; }
  bool is_free(TrimVariable v) const { return free[static_cast<int>(v)]; }
  int free_count() const;
};

struct TrimOptions {
  /// Convergence: the largest residual (m/s^2, rad/s^2, rotor rad/s^2) must be below this.
  double tolerance = 1e-9;
  int max_iterations = 200;
};

/// The outcome of a trim. On failure the fields hold the last iterate, for inspection.
struct TrimResult {
  bool converged = false;
  /// "trimmed", or why not: a saturated control, alpha beyond stall, too tight a turn, the
  /// solver's stop reason. Always filled.
  std::string message;
  StateVector state;                    ///< the trimmed state (Model::state_names() order)
  std::vector<std::string> state_names;
  Controls controls;                    ///< the trimmed commands
  std::array<double, kTrimVariableCount> variables{};  ///< every trim variable at the solution
  double pitch = 0.0;                   ///< pitch angle of R_NB (rad)
  double yaw = 0.0;                     ///< yaw angle of R_NB (rad), the spec's yaw
  /// The residuals: the 6 accelerations, then the derivatives of the extra states (actuators,
  /// turbulence filters, rotor speeds; not the discrete gusts' distances, which grow like a
  /// position). The extra states are settled, so theirs are 0 unless a component cannot settle.
  std::vector<double> residual;
  std::vector<std::string> residual_names;  ///< "u_dot_mps2", ..., "r_dot_radps2", "<state>_dot"
  double residual_norm = 0.0;           ///< max |residual|
  int iterations = 0;                   ///< Levenberg-Marquardt iterations
  int evaluations = 0;                  ///< derivative evaluations
  double get(TrimVariable v) const { return variables[static_cast<int>(v)]; }
};

/// Solves the trim. Throws ConfigError only for a malformed spec (not exactly 6 free variables, a
/// non-finite value, a non-positive airspeed); every numerical outcome is in the result.
TrimResult trim(const Model& model, const TrimSpec& spec, const TrimOptions& options = {});

/// The state of a trim's flight condition for the given variables (no solving): attitude from
/// roll, alpha, beta and gamma; velocity from the airspeed and the wind; the turn's body rates;
/// actuators settled at the commands. Exposed for tests and for linearizing at a hand-made point.
StateVector make_trim_state(const Model& model, const TrimSpec& spec,
                            const std::array<double, kTrimVariableCount>& variables);

}  // namespace uavdyn
