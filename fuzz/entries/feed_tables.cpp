// Entry functions of the line-based readers: control tables and CSV logs.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "fuzz_entries.hpp"
#include "io/internal/sections.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/io/csv_log_reader.hpp"
#include "uavdyn/math/types.hpp"
#include "uavdyn/sim/control_timeline.hpp"

namespace uavdyn::fuzz {

namespace {

/// A broken invariant of a reader's result: a finding, like a crash.
void require(bool condition) {
  if (!condition) {
    std::abort();
  }
}

/// Evaluates a timeline of the table on `channel` at each breakpoint and half-way between them:
/// every command must be finite.
void evaluate_table(ControlChannel channel, const std::vector<double>& times, const std::vector<double>& values) {
  ControlTimelineParams params;
  ControlEvent table;
  table.kind = ControlEvent::Kind::table;
  table.channel = channel;
  table.times = times;
  table.values = values;
  params.events.push_back(table);
  try {
    params.validate();
  } catch (const ConfigError&) {
    return;  // fewer than 2 rows: the loader reports that itself
  }
  const ControlTimeline timeline(params);
  const auto command = [&](double t) {
    const Controls u = timeline.at(t);
    return channel == ControlChannel::throttle ? u.throttle : u.elevator;
  };
  for (std::size_t i = 0; i < times.size(); ++i) {
    require(std::isfinite(command(times[i])));
    if (i + 1 < times.size()) {
      require(std::isfinite(command(0.5 * times[i] + 0.5 * times[i + 1])));  // no overflow of the sum
    }
  }
}

/// One reading of the table as controls_loader.cpp does it: surfaces in degrees (scaled to rad),
/// the throttle as is. Throws ConfigError.
void read_table(const std::string& text, ControlChannel channel) {
  std::vector<double> times;
  std::vector<double> values;
  const double scale = channel == ControlChannel::throttle ? 1.0 : kRadPerDeg;
  io_detail::parse_control_table(text, "fuzz.csv", scale, times, values);
  require(times.size() == values.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    require(std::isfinite(times[i]) && std::isfinite(values[i]));
    require(i == 0 || times[i] > times[i - 1]);
  }
  evaluate_table(channel, times, values);
}

}  // namespace

Outcome feed_control_table(std::string_view input) {
  const std::string text(input);
  try {
    read_table(text, ControlChannel::elevator);
    read_table(text, ControlChannel::throttle);
    return {true, ""};
  } catch (const ConfigError& e) {
    return {false, e.what()};
  }
}

Outcome feed_csv_log(std::string_view input) {
  try {
    const CsvLog log = parse_csv_log(std::string(input), "fuzz.csv");
    require(!log.column_names.empty() && !log.reason.empty());
    require(log.values.size() == log.rows * log.column_names.size());
    return {true, ""};
  } catch (const ConfigError& e) {
    return {false, e.what()};
  }
}

}  // namespace uavdyn::fuzz
