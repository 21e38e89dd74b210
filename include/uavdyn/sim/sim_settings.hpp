#pragma once
/// @file
/// The settings of one run of simulate() (keys of a scenario's `simulation` and `output`
/// sections), apart from the simulator so that the scenario's plain data need not include it.

#include <cstdint>
#include <string>

namespace uavdyn {

/// Which integrator flies the run.
enum class IntegratorKind {
  rk4,   ///< fixed-step classical Runge-Kutta, step `step`
  dp45,  ///< adaptive Dormand-Prince 5(4), tolerances rtol/atol, largest step `step`
};

/// Settings of one run. Times in s.
struct SimSettings {
  double duration = 10.0;                   ///< end time (s), > 0; key duration_s
  IntegratorKind integrator = IntegratorKind::rk4;  ///< key integrator: rk4 | dp45
  double step = 0.01;                       ///< RK4 step; DP45 largest step (s), > 0; key step_s
  double rtol = 1e-9;                       ///< DP45 relative tolerance; key rtol
  double atol = 1e-9;                       ///< DP45 absolute tolerance; key atol
  double output_interval = 0.1;             ///< time between logged samples (s), > 0; key output.rate_hz = 1 / output_interval
  bool stop_at_ground = true;               ///< key stop.at_ground
  double ground_height = 0.0;               ///< stop when h < this (m); key stop.min_h_m
  /// Seed of the run's turbulence noise (one stream per run; the same seed gives the same
  /// turbulence bit for bit); key seed.
  std::uint64_t seed = 1;

  /// Throws ConfigError naming `prefix`.<key>, the value and the rule: duration_s, step_s, rtol and
  /// atol finite and > 0, output_interval finite and > 0, stop.min_h_m finite.
  void validate(const std::string& prefix = "simulation") const;
};

}  // namespace uavdyn
