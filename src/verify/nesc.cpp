// The NESC atmospheric check-cases (uavdyn/verify/nesc.hpp).

#include "uavdyn/verify/nesc.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <variant>

#include "uavdyn/assembly/scenario_flight.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/sim/controller.hpp"
#include "uavdyn/sim/simulator.hpp"
#include "verify/internal/csv_table.hpp"
#include "verify/internal/fold.hpp"

namespace uavdyn {

namespace {

// 1716.56 ft lbf/(slug degR) in J/(kg K): the gas constant of several of the NASA tools.
constexpr double kToolsGasConstant = 287.0526;

constexpr const char* kReference = "NASA/TM-2015-218675, envelope of the 6 NASA tools";

double wrap180(double a) { return std::remainder(a, 360.0); }

/// A flown scenario: its log rows keyed by time in ms, and the column index of each name.
struct Log {
  std::map<long, std::vector<double>> rows;
  std::map<std::string, std::size_t> column;
  SimResult result;
};

/// Flies `scenario` as `uavdyn sim` does (ScenarioFlight: its start, a trim if it asks for one, and
/// its controller: the control timeline, the closed loop or its DAVE-ML law), logging the
/// components' loads too (the F-16 cases compare the aerodynamic ones).
Log fly(const Scenario& scenario) {
  const ScenarioFlight flight(scenario);
  const std::unique_ptr<Controller> controller = flight.make_controller();
  Log log;
  LogOptions options;
  options.component_forces = true;
  const std::vector<std::string> columns = flight.log_column_names(*controller, options);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    log.column[columns[i]] = i;
  }
  std::vector<double> row(columns.size());
  log.result = flight.fly(*controller, [&](const FlightCondition& fc, const StateVector& x) {
    flight.fill_log_row(*controller, fc, x, row.data(), options);
    log.rows[std::lround(fc.t * 1000.0)] = row;
  });
  return log;
}

/// The times of the steps of the scenario's DAVE-ML controller: its command steps and the moves of
/// its cross-track line.
std::vector<double> command_times(const Scenario& scenario) {
  std::vector<double> out;
  if (scenario.controller) {
    for (const DavemlCommandStep& c : scenario.controller->law.commands) {
      out.push_back(c.t_s);
    }
    for (const auto& [t_s, offset] : scenario.controller->law.track_offsets) {
      out.push_back(t_s);
    }
  }
  return out;
}

/// The reason a sample is excused, or null: an aerodynamic load at a command step, or one of the
/// case's known differences.
const std::string* excuse_of(const NescCase& c, const std::vector<double>& steps, double t,
                             const std::string& variable) {
  static const std::string kAtStep =
      "a command step: the loads jump with the surfaces at that instant, and the tools sample it on either side "
      "(sim 02 before the step, sims 04 and 05 after it; uavdyn before)";
  const bool aero = variable.rfind("aero_body", 0) == 0;
  for (double ts : steps) {
    if (aero && std::abs(t - ts) < 1e-9) {
      return &kAtStep;
    }
  }
  for (const NescExcuse& e : c.excuses) {
    const bool match = variable == e.variable || (e.variable == "aero_body" && aero);
    if (match && t >= e.from_s - 1e-9 && t <= e.to_s + 1e-9) {
      return &e.reason;
    }
  }
  return nullptr;
}

}  // namespace

std::vector<NescSample> read_nesc_samples(const std::string& path) {
  const verify_detail::CsvTable t = verify_detail::read_csv_table(path);
  const std::vector<std::string> fixed = {"time_s", "variable", "n_sims", "mean", "min", "max", "spread"};
  if (t.header.size() <= fixed.size() || !std::equal(fixed.begin(), fixed.end(), t.header.begin())) {
    throw ConfigError(fmt::format("{}:1: header '{}': must start with {},sim_01", path, fmt::join(t.header, ","),
                                  fmt::join(fixed, ",")));
  }
  std::vector<NescSample> out;
  out.reserve(t.rows.size());
  for (const verify_detail::CsvTable::Row& row : t.rows) {
    NescSample s;
    s.line = row.line;
    s.time = t.number(row, 0);
    if (!(s.time >= 0.0)) {
      throw ConfigError(fmt::format("{}:{}: time_s = {}: must be >= 0", path, row.line, s.time));
    }
    s.variable = t.text(row, 1);
    if (s.variable.empty()) {
      throw ConfigError(fmt::format("{}:{}: variable is empty", path, row.line));
    }
    const double n_sims = t.number(row, 2);
    if (!t.optional_number(row, 3, s.mean)) {
      s.mean = std::nan("");
    }
    for (std::size_t i = fixed.size(); i < row.cells.size(); ++i) {
      double v = 0.0;
      if (t.optional_number(row, i, v)) {
        s.sims.push_back(v);
      }
    }
    if (n_sims != static_cast<double>(s.sims.size())) {
      throw ConfigError(fmt::format("{}:{}: n_sims = {}, but {} tools' values are given", path, row.line,
                                    t.text(row, 2), s.sims.size()));
    }
    out.push_back(std::move(s));
  }
  return out;
}

NescComparison compare_nesc(const NescCase& c, const Scenario& scenario, const std::vector<NescSample>& samples) {
  if (!std::holds_alternative<Us1976Params>(scenario.atmosphere)) {
    throw ConfigError(fmt::format("{}: the NESC case {} needs the us1976 atmosphere", scenario.file, c.id));
  }
  // The flights: as given; with the tools' gas constant (its difference, factor 1); at half the
  // step (Richardson's estimate of a first-order effect of the step and the controller's hold,
  // factor 2).
  struct Effect {
    Log log;
    double factor;
  };
  const Log log = fly(scenario);
  std::vector<Effect> effects;
  Scenario tools_gas = scenario;
  std::get<Us1976Params>(tools_gas.atmosphere).gas_constant = kToolsGasConstant;
  effects.push_back({fly(tools_gas), 1.0});
  if (c.step_effect) {
    Scenario half = scenario;
    half.simulation.step /= 2;
    effects.push_back({fly(half), 2.0});
  }

  NescComparison out;
  out.check.id = "nesc." + c.id;
  out.check.reference = kReference;
  std::vector<const Log*> flown = {&log};
  for (const Effect& e : effects) {
    flown.push_back(&e.log);
  }
  for (const Log* l : flown) {
    if (l->result.reason != StopReason::completed) {
      out.check.error = fmt::format("{}: the flight stopped early: {}", scenario.file, l->result.message);
      return out;
    }
  }
  const std::vector<double> steps = command_times(scenario);
  const std::map<std::string, NescVariableRule>& rules = nesc_variable_rules(c.rules);
  for (const NescSample& s : samples) {
    const auto rule_it = rules.find(s.variable);
    if (rule_it == rules.end() || s.sims.empty()) {
      continue;
    }
    const NescVariableRule& rule = rule_it->second;
    const long key = std::lround(s.time * 1000.0);
    const auto row = log.rows.find(key);
    const auto col = log.column.find(rule.column);
    bool logged = row != log.rows.end() && col != log.column.end();
    for (const Effect& e : effects) {
      logged = logged && e.log.rows.count(key) > 0;
    }
    if (!logged) {
      out.check.error = fmt::format("{}:{}: no uavdyn value of {} at t = {} s (log column {})", c.samples, s.line,
                                    s.variable, s.time, rule.column);
      return out;
    }
    const double ours = row->second[col->second] / rule.scale;
    double tolerance = rule.tolerance + rule.relative * std::abs(ours);
    for (const Effect& e : effects) {
      const double other = e.log.rows.at(key)[col->second] / rule.scale;
      tolerance += e.factor * (rule.angle ? std::abs(wrap180(ours - other)) : std::abs(ours - other));
    }
    // Differences to each tool; inside the envelope means 0 lies between the extremes.
    double lo = 1e300, hi = -1e300;
    for (double v : s.sims) {
      const double d = rule.angle ? wrap180(ours - v) : ours - v;
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    double excess = std::max({0.0, lo, -hi});  // distance outside the envelope
    if (!std::isfinite(ours)) {
      excess = std::nan("");
    }
    const double from_mean = rule.angle ? std::abs(wrap180(ours - s.mean)) : std::abs(ours - s.mean);
    double& worst_excess = out.worst_excess[s.variable];
    worst_excess = std::max(worst_excess, excess);
    double& worst_from_mean = out.worst_from_mean[s.variable];
    worst_from_mean = std::max(worst_from_mean, from_mean);
    if (!(excess <= tolerance)) {
      if (const std::string* why = excuse_of(c, steps, s.time, s.variable); why != nullptr && std::isfinite(excess)) {
        out.excused.push_back({s.time, s.variable, ours, lo, hi, excess, tolerance, *why});
        ++out.check.excused;
        continue;
      }
      out.misses.push_back({s.time, s.variable, ours, lo, hi, excess, tolerance, ""});
    }
    verify_detail::fold(out.check, excess, tolerance,
                        [&] { return fmt::format("{} at t = {:g} s", s.variable, s.time); });
  }
  return out;
}

NescComparison compare_nesc_case(const NescCase& c, const VerifyData& data) {
  try {
    const Scenario scenario = load_scenario(data.nesc(c.scenario));
    return compare_nesc(c, scenario, read_nesc_samples(data.reference(c.samples)));
  } catch (const ConfigError& e) {
    NescComparison out;
    out.check.id = "nesc." + c.id;
    out.check.reference = kReference;
    out.check.error = e.what();
    return out;
  }
}

}  // namespace uavdyn
