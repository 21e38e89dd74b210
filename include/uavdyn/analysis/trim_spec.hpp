#pragma once
/// @file
/// What to trim for: the trim variables, which are free and which held, and the turn, height and
/// yaw of the steady flight (analysis/trim.hpp solves it). Plain data, so that a scenario's
/// `initial.trim` can hold one without the solver.

#include <array>
#include <limits>
#include <string_view>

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

}  // namespace uavdyn
