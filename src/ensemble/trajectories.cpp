#include "uavdyn/ensemble/trajectories.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstddef>
#include <limits>

#include "uavdyn/core/closest_name.hpp"
#include "uavdyn/core/error.hpp"

namespace uavdyn {

namespace {

constexpr long kMaxEvery = 1000000000;

long checked_every(long value, const char* name) {
  if (value < 1 || value > kMaxEvery) {
    throw ConfigError(fmt::format("trajectories: {} = {}: must be in [1, 10^9]", name, value));
  }
  return value;
}

}  // namespace

TrajectoryPlan::TrajectoryPlan(const TrajectoryOptions& options, const std::vector<std::string>& log_columns,
                               long max_log_rows)
    : every_sample_(checked_every(options.every_sample, "every_sample")),
      every_run_(checked_every(options.every_run, "every_run")) {
  if (max_log_rows < 1) {
    throw ConfigError(fmt::format("trajectories: max_log_rows = {}: must be >= 1", max_log_rows));
  }
  std::vector<std::string> wanted{"time_s"};
  for (const std::string& c : options.columns) {
    if (c == "time_s") {
      continue;  // always first
    }
    if (std::find(wanted.begin(), wanted.end(), c) != wanted.end()) {
      throw ConfigError(fmt::format("trajectories: column '{}' is given twice", c));
    }
    wanted.push_back(c);
  }
  for (const std::string& c : wanted) {
    const auto it = std::find(log_columns.begin(), log_columns.end(), c);
    if (it == log_columns.end()) {
      const auto near = find_closest_name(c, log_columns);
      throw ConfigError(fmt::format("trajectories: column '{}' is not a log column{}", c,
                                    near ? fmt::format(" (did you mean '{}'?)", *near) : ""));
    }
    names_.push_back(c);
    index_.push_back(static_cast<long>(it - log_columns.begin()));
  }
  max_samples_ = (max_log_rows + every_sample_ - 1) / every_sample_;
}

long TrajectoryPlan::saved_runs(long first, long runs) const {
  if (runs < 1) {
    return 0;
  }
  // Multiples of m in [first, first + runs - 1].
  const long last = first + runs - 1;
  const long up_to_last = last / every_run_ + 1;                          // multiples in [0, last]
  const long below_first = first == 0 ? 0 : (first - 1) / every_run_ + 1;  // multiples in [0, first - 1]
  return up_to_last - below_first;
}

double TrajectoryPlan::bytes(long first, long runs) const {
  return static_cast<double>(saved_runs(first, runs)) * static_cast<double>(max_samples_) *
         static_cast<double>(names_.size()) * 8.0;
}

void check_trajectory_bytes(const TrajectoryPlan& plan, long first, long runs) {
  if (const double bytes = plan.bytes(first, runs); bytes > kMaxTrajectoryBytes) {
    throw ConfigError(fmt::format("trajectories: {} saved runs x {} samples x {} columns x 8 bytes = {:.4g} bytes: "
                                  "more than the {:.4g} bytes a trajectory file may hold (save every k-th sample "
                                  "or every m-th run, or fewer columns)",
                                  plan.saved_runs(first, runs), plan.max_samples(), plan.columns().size(), bytes,
                                  kMaxTrajectoryBytes));
  }
}

TrajectoryRecorder::TrajectoryRecorder(const TrajectoryPlan& plan, std::vector<double>& out)
    : plan_(&plan), out_(&out), capacity_(static_cast<std::size_t>(plan.max_samples()) * plan.columns().size()) {
  out.clear();
  out.reserve(capacity_);
}

void TrajectoryRecorder::add(const double* row) {
  const long i = seen_++;
  // max_log_rows bounds the samples of a run, so the buffer never fills; the check keeps add()
  // from allocating even if it did.
  if (i % plan_->every_sample() != 0 || out_->size() + plan_->indices().size() > capacity_) {
    return;
  }
  for (const long c : plan_->indices()) {
    out_->push_back(row[c]);
  }
}

TrajectorySet::TrajectorySet(const TrajectoryPlan& plan, long first, long runs)
    : plan_(&plan), first_(first), runs_(runs) {
  const long m = plan.every_run();
  first_saved_ = (first + m - 1) / m * m;
  const long n = plan.saved_runs(first, runs);
  rows_.resize(static_cast<std::size_t>(n));
  ended_.assign(static_cast<std::size_t>(n), 0);
}

void TrajectorySet::add(long run, const std::vector<double>& samples) {
  if (!plan_->keeps(run) || run < first_ || run >= first_ + runs_) {
    return;
  }
  const auto i = static_cast<std::size_t>((run - first_saved_) / plan_->every_run());
  rows_[i] = samples;
  ended_[i] = 1;
}

TrajectorySet::Cube TrajectorySet::take_cube() {
  Cube c;
  c.columns = plan_->columns().size();
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    if (ended_[i]) {
      c.run.push_back(first_saved_ + static_cast<long>(i) * plan_->every_run());
      c.samples_per_run.push_back(static_cast<long>(rows_[i].size() / c.columns));
      c.samples = std::max(c.samples, rows_[i].size() / c.columns);
      rows.push_back(std::move(rows_[i]));
    }
  }
  c.runs = rows.size();
  c.values.assign(c.runs * c.samples * c.columns, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < c.runs; ++i) {
    std::copy(rows[i].begin(), rows[i].end(), c.values.begin() + static_cast<std::ptrdiff_t>(i * c.samples * c.columns));
  }
  return c;
}

}  // namespace uavdyn
