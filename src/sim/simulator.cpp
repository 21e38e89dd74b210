#include "uavdyn/sim/simulator.hpp"

#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "uavdyn/core/error.hpp"
#include "uavdyn/sim/integrators.hpp"
#include "uavdyn/sim/step_core.hpp"

namespace uavdyn {

namespace {

/// The parts of a run shared by both integrators: sampling, stop checks and progress.
class RunMonitor {
 public:
  RunMonitor(const Model& model, const SimSettings& settings, const SampleSink& sink, const ProgressSink& progress,
             const std::atomic<bool>* stop_request)
      : model_(model),
        s_(settings),
        sink_(sink),
        progress_(progress),
        stop_request_(stop_request),
        wall_start_(Clock::now()) {}

  /// Whether the caller asked the run to stop; sets the result when it did.
  bool interrupted(double t) {
    if (stop_request_ == nullptr || !stop_request_->load(std::memory_order_relaxed)) {
      return false;
    }
    stop(StopReason::interrupted, t, fmt::format("interrupted at t = {} s of {} s", t, s_.duration));
    return true;
  }

  /// Next output time after the last emitted sample.
  double next_output_time() const { return static_cast<double>(next_index_) * s_.output_interval; }

  void emit(double t, const StateVector& x, const Controls& u) {
    if (sink_) {
      sink_(model_.calc_flight_condition(t, x, u, FlightConditionDetail::full), x);
    }
    ++result_.samples;
    last_emitted_ = t;
    while (next_output_time() <= t) {
      ++next_index_;
    }
  }

  /// Checks the state after an accepted step; returns false (and sets the result) when the run stops
  /// for a reason other than the ground.
  bool state_is_usable(double t, const StateVector& x) {
    if (!x.allFinite()) {
      stop(StopReason::nonfinite, t, nonfinite_stop_message(model_, x, t));
      return false;
    }
    const FlightCondition fc = model_.calc_flight_condition(t, x, FlightConditionDetail::stepping);
    if (fc.atmosphere.out_of_range) {
      stop(StopReason::atmosphere_range, t, atmosphere_stop_message(fc.geo.h, t));
      return false;
    }
    return true;
  }

  bool below_ground(double t, const StateVector& x) const {
    return s_.stop_at_ground &&
           model_.calc_flight_condition(t, x, FlightConditionDetail::stepping).geo.h < s_.ground_height;
  }

  void stop(StopReason reason, double t, std::string message) {
    result_.reason = reason;
    result_.t_end = t;
    result_.message = std::move(message);
  }

  void count_step(double t) {
    ++result_.steps;
    if (progress_ && (result_.steps & 1023) == 0) {
      const auto now = Clock::now();
      if (now - last_progress_ > std::chrono::seconds(1) && now - wall_start_ > std::chrono::seconds(1)) {
        progress_(t, s_.duration);
        last_progress_ = now;
      }
    }
  }

  SimResult finish(double t, const StateVector& x, const Controls& u) {
    if (result_.message.empty()) {
      result_.t_end = t;
      result_.message = fmt::format("reached the end time t = {} s", t);
    }
    if (last_emitted_ != t && x.allFinite()) {
      emit(t, x, u);
    }
    return result_;
  }

  void ground_stop(double t) { stop(StopReason::ground, t, ground_stop_message(s_.ground_height, t)); }

 private:
  using Clock = std::chrono::steady_clock;
  const Model& model_;
  const SimSettings& s_;
  const SampleSink& sink_;
  const ProgressSink& progress_;
  const std::atomic<bool>* stop_request_;
  Clock::time_point wall_start_;
  Clock::time_point last_progress_{};
  SimResult result_;
  long next_index_ = 0;
  double last_emitted_ = -1.0;
};

/// RK4 on the stepping core. The time rule: t = t_anchor + n h, where t_anchor is the last output
/// time that a step landed on; a step that would reach or pass the next output time (within 1e-9 h)
/// is shortened or lengthened to land on it exactly, and the count restarts there. So a run whose
/// output interval is a multiple of h takes duration / h steps, with no drift from summing h.
SimResult run_rk4(const Model& model, const StateVector& x0, const SimSettings& s, Controller& controller,
                  RunMonitor& mon) {
  const bool reads_state = controller.reads_state();
  StepCoreSettings cs;
  cs.stop_at_ground = s.stop_at_ground;
  cs.ground_height = s.ground_height;
  cs.seed = s.seed;
  // A controller that reads the state sees the full flight condition at each step's start; else
  // the core computes only what it reads itself (the samples compute their own, in full).
  cs.detail = reads_state ? FlightConditionDetail::full : FlightConditionDetail::stepping;
  StepCore core(model, cs);
  Controls u = controller.initial_controls();
  core.reset(x0, 0.0, u);
  const auto input = [&] {
    return reads_state ? ControllerInput{core.t(), &core.x(), &core.flight_condition()}
                       : ControllerInput{core.t(), nullptr, nullptr};
  };
  controller.reset(input());
  mon.emit(0.0, x0, u);
  double t_anchor = 0.0;
  long n = 0;  // steps since t_anchor
  while (core.t() < s.duration) {
    if (mon.interrupted(core.t())) {
      return mon.finish(core.t(), core.x(), u);
    }
    const double t_out = std::min(mon.next_output_time(), s.duration);
    double t_next = t_anchor + static_cast<double>(n + 1) * s.step;
    double h = s.step;
    const bool lands_on_output = t_next >= t_out - 1e-9 * s.step;
    if (lands_on_output) {
      t_next = t_out;
      h = t_out - core.t();
    }
    controller.update(input(), u);
    const long before = core.steps();
    const bool going = core.step(h, t_next, u);
    if (core.steps() > before) {
      mon.count_step(core.t());
    }
    if (!going) {
      mon.stop(core.reason(), core.stop_time(), core.message());
      return mon.finish(core.t(), core.x(), u);
    }
    if (lands_on_output) {
      t_anchor = t_out;
      n = 0;
      mon.emit(core.t(), core.x(), u);
    } else {
      ++n;
    }
  }
  return mon.finish(core.t(), core.x(), u);
}

SimResult run_dp45(const Model& model, const StateVector& x0, const SimSettings& s, Controller& controller,
                   RunMonitor& mon) {
  const bool reads_state = controller.reads_state();
  FlightCondition fc;
  const auto input = [&](double t, const StateVector& x) {
    if (!reads_state) {
      return ControllerInput{t, nullptr, nullptr};
    }
    fc = model.calc_flight_condition(t, x, FlightConditionDetail::full);
    return ControllerInput{t, &x, &fc};
  };
  Controls u = controller.initial_controls();
  controller.reset(input(0.0, x0));
  DerivativeData data = model.make_data();
  const StepInputs no_noise;  // DP45 flies without turbulence (simulate refuses it)
  const auto f = [&](double t, const StateVector& x, StateVector& xdot) {
    model.calc_derivative(t, x, u, no_noise, xdot, &data);
  };
  DormandPrince45Settings ds;
  ds.rtol = s.rtol;
  ds.atol = s.atol;
  ds.h_max = s.step;
  DormandPrince45 dp(ds);
  StateVector x_out = x0;
  if (dp.init(f, 0.0, x0) != StepStatus::ok) {
    mon.state_is_usable(0.0, x0);
    mon.stop(StopReason::nonfinite, 0.0, "the derivative is non-finite at t = 0 s");
    return mon.finish(0.0, x0, u);
  }
  mon.emit(0.0, x0, u);
  const auto dense = [&](double tau, StateVector& out) {
    dp.interpolate(tau, out);
    normalize_attitude(out);
  };
  while (dp.t() < s.duration) {
    if (mon.interrupted(dp.t())) {
      return mon.finish(dp.t(), dp.x(), u);
    }
    controller.update(input(dp.t(), dp.x()), u);
    const StepStatus status = dp.step(f, s.duration);
    if (status != StepStatus::ok) {
      const StepFailure& fail = dp.last_failure();
      if (status == StepStatus::nonfinite) {
        mon.stop(StopReason::nonfinite, dp.t(),
                 fmt::format("the state became non-finite in the step from t = {} s (state index {})", fail.t,
                             fail.component));
      } else {
        mon.stop(StopReason::integrator_failure, dp.t(),
                 fmt::format("the adaptive step fell to {:.3g} s at t = {} s ({})", fail.h, fail.t,
                             to_string(status)));
      }
      return mon.finish(dp.t(), dp.x(), u);
    }
    dp.project([](StateVector& x) { normalize_attitude(x); });
    mon.count_step(dp.t());
    if (!mon.state_is_usable(dp.t(), dp.x())) {
      return mon.finish(dp.t(), dp.x(), u);
    }
    double t_stop = dp.t();
    const bool ground = mon.below_ground(dp.t(), dp.x());
    if (ground) {
      t_stop = find_ground_crossing(model, dp.t_prev(), dp.t(), s.ground_height, dense, x_out);
    }
    for (double t_out = mon.next_output_time(); t_out <= t_stop && t_out < s.duration;
         t_out = mon.next_output_time()) {
      dense(t_out, x_out);
      mon.emit(t_out, x_out, u);
    }
    if (ground) {
      dense(t_stop, x_out);
      mon.ground_stop(t_stop);
      return mon.finish(t_stop, x_out, u);
    }
  }
  return mon.finish(dp.t(), dp.x(), u);
}

}  // namespace

SimResult simulate(const Model& model, const StateVector& x0, const SimSettings& settings,
                   const ControlSchedule& controls, const SampleSink& sink, const ProgressSink& progress,
                   const std::atomic<bool>* stop_request) {
  ScheduleController controller(controls);
  return simulate(model, x0, settings, controller, sink, progress, stop_request);
}

SimResult simulate(const Model& model, const StateVector& x0, const SimSettings& settings, Controller& controller,
                   const SampleSink& sink, const ProgressSink& progress, const std::atomic<bool>* stop_request) {
  settings.validate();
  if (model.has_turbulence() && settings.integrator != IntegratorKind::rk4) {
    throw ConfigError("simulation.integrator: turbulence needs the fixed-step rk4 integrator");
  }
  RunMonitor mon(model, settings, sink, progress, stop_request);
  if (!x0.allFinite() || x0.size() != model.state_count()) {
    mon.stop(StopReason::nonfinite, 0.0,
             fmt::format("the initial state is invalid (size {}, model needs {}; or non-finite)", x0.size(),
                         model.state_count()));
    return mon.finish(0.0, x0, Controls{});
  }
  return settings.integrator == IntegratorKind::rk4 ? run_rk4(model, x0, settings, controller, mon)
                                                    : run_dp45(model, x0, settings, controller, mon);
}

}  // namespace uavdyn
