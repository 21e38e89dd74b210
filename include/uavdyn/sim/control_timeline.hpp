#pragma once
/// @file
/// Commands as a function of time: constant values plus events (steps, doublets, ramps) and
/// tables of time against value, so that a user can fly a doublet response from a single file.

#include <string>
#include <vector>

#include "uavdyn/vocabulary/controls.hpp"

namespace uavdyn {

/// The command a timeline event acts on.
enum class ControlChannel { elevator, aileron, rudder, throttle, flaps };

/// One event of a timeline. Surface values in rad, throttle in 0..1; times in s.
struct ControlEvent {
  enum class Kind {
    step,     ///< adds `amplitude` from `start` on
    doublet,  ///< adds +amplitude over [start, start + duration/2), -amplitude over [.., start + duration)
    ramp,     ///< adds amplitude (t - start) / duration over [start, start + duration], then holds it
    table,    ///< replaces the channel's value by linear interpolation in (times, values), held at the ends
  };
  Kind kind = Kind::step;
  ControlChannel channel = ControlChannel::elevator;
  double start = 0.0;
  double duration = 0.0;
  double amplitude = 0.0;
  std::vector<double> times;   ///< table only: strictly increasing (s)
  std::vector<double> values;  ///< table only: same size as times
};

/// Base commands and the events on top of them. Tables replace their channel's base value; steps,
/// doublets and ramps add to it, in the order given.
struct ControlTimelineParams {
  Controls base;
  std::vector<ControlEvent> events;

  /// Throws ConfigError "prefix.events[i]...: rule" for a non-finite value, a negative start, a
  /// non-positive duration of a doublet or ramp, or a table with fewer than 2 points, unequal sizes
  /// or times that do not increase.
  void validate(const std::string& prefix = "controls") const;
};

/// An immutable timeline; at(t) allocates nothing.
class ControlTimeline {
 public:
  explicit ControlTimeline(const ControlTimelineParams& params = {});

  /// The commands at time t (s).
  Controls at(double t) const;
  Controls operator()(double t) const { return at(t); }

  const ControlTimelineParams& params() const { return params_; }

 private:
  ControlTimelineParams params_;
};

}  // namespace uavdyn
