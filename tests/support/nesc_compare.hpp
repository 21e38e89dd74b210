#pragma once
// The comparison of a flown NESC check-case with the digest of the NASA tools' trajectories
// (tests/data/nesc/Atmos_NN_samples.csv): the same rules as tests/reference/test_nesc.cpp (cases 1
// to 10), shared here for the F-16 cases (tests/reference/test_nesc_f16.cpp) until the comparison
// moves into the library (`uavdyn verify`). Header-only; tests/support is on every test program's
// include path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace uavdyn::test::nesc {

constexpr double kFt = 0.3048;                                     // m per ft (exact)
constexpr double kSlugPerFt3 = 14.5939029372 / (kFt * kFt * kFt);  // kg/m^3 per slug/ft^3
constexpr double kPsf = 4.4482216152605 / (kFt * kFt);             // Pa per lbf/ft^2
constexpr double kKnot = 1852.0 / 3600.0;                          // m/s per kt
constexpr double kLbf = 4.4482216152605;                           // N per lbf
// 1716.56 ft lbf/(slug degR) in J/(kg K): the gas constant of several of the NASA tools.
constexpr double kToolsGasConstant = 287.0526;

/// How a NESC variable is computed from a uavdyn log column, and how closely it must agree.
struct VariableRule {
  const char* column;     // uavdyn log column
  double scale;           // NESC value = uavdyn value / scale
  double tolerance;       // added on both sides of the tools' envelope, in NESC units
  bool angle = false;     // compare modulo 360 deg
  double relative = 0.0;  // further tolerance, relative to the value
};

/// One row of a digest: a variable at a time, and each tool's value.
struct Sample {
  double time;
  std::string variable;
  double mean;
  std::vector<double> sims;  // the tools that output the variable
};

inline std::vector<Sample> read_samples(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::vector<Sample> out;
  std::string line;
  std::getline(in, line);  // header: time_s,variable,n_sims,mean,min,max,spread,sim_..
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<std::string> f;
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      f.push_back(cell);
    }
    if (f.size() < 7) {
      continue;
    }
    Sample s{std::stod(f[0]), f[1], f[3].empty() ? NAN : std::stod(f[3]), {}};
    for (size_t i = 7; i < f.size(); ++i) {
      if (!f[i].empty()) {
        s.sims.push_back(std::stod(f[i]));
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

inline double wrap180(double a) { return std::remainder(a, 360.0); }

/// A flown scenario: its log rows keyed by time in ms, and the column index of each name.
struct Log {
  std::map<long, std::vector<double>> rows;
  std::map<std::string, size_t> column;
};

/// The worst distances of one case, per variable (before the tolerance), for the notes.
struct Worst {
  std::map<std::string, double> excess, from_mean, tolerance;
  std::map<std::string, double> excused;  // worst excess beyond the tolerance of the excused samples
  int compared = 0;                       // samples compared (the excused ones included)
};

/// A second flight whose difference from the first, times `factor`, widens the tolerance (the
/// tools' gas constant: factor 1; half the step, for the Richardson estimate of a first-order
/// effect of the step and the controller's sample-and-hold: factor 2).
struct Effect {
  const Log* log;
  double factor;
};

/// Compares `log` with the digest: each sample of a variable with a rule must lie inside the
/// envelope of the tools, widened by the rule's tolerance and by each effect (factor |log -
/// effect.log|). Fails the test (EXPECT) for each sample outside, except for the samples that
/// `excused(time, variable)` names, which are only reported (their worst excess in w.excused).
template <class Excused>
Worst compare_with_tools(const std::string& id, const std::vector<Sample>& samples, const Log& log,
                         const std::vector<Effect>& effects, const std::map<std::string, VariableRule>& rules,
                         Excused&& excused) {
  Worst w;
  const std::map<std::string, size_t>& col = log.column;
  for (const Sample& s : samples) {
    const auto rule_it = rules.find(s.variable);
    if (rule_it == rules.end() || s.sims.empty()) {
      continue;
    }
    const VariableRule& rule = rule_it->second;
    const long key = std::lround(s.time * 1000.0);
    bool have = log.rows.count(key) > 0;
    for (const Effect& e : effects) {
      have = have && e.log->rows.count(key) > 0;
    }
    if (!have) {
      ADD_FAILURE() << "no uavdyn sample at t = " << s.time;
      return w;
    }
    if (!col.count(rule.column)) {
      ADD_FAILURE() << "no log column " << rule.column;
      return w;
    }
    const double ours = log.rows.at(key)[col.at(rule.column)] / rule.scale;
    double tolerance = rule.tolerance + rule.relative * std::abs(ours);
    for (const Effect& e : effects) {
      const double other = e.log->rows.at(key)[col.at(rule.column)] / rule.scale;
      tolerance += e.factor * (rule.angle ? std::abs(wrap180(ours - other)) : std::abs(ours - other));
    }
    double lo = 1e300, hi = -1e300;
    for (double v : s.sims) {
      const double d = rule.angle ? wrap180(ours - v) : ours - v;
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    const double excess = std::max({0.0, lo, -hi});  // distance outside the envelope
    const double from_mean = rule.angle ? std::abs(wrap180(ours - s.mean)) : std::abs(ours - s.mean);
    w.excess[s.variable] = std::max(w.excess[s.variable], excess);
    w.from_mean[s.variable] = std::max(w.from_mean[s.variable], from_mean);
    w.tolerance[s.variable] = std::max(w.tolerance[s.variable], tolerance);
    ++w.compared;
    if (excused(s.time, s.variable)) {
      w.excused[s.variable] = std::max(w.excused[s.variable], excess - tolerance);
      continue;
    }
    EXPECT_LE(excess, tolerance) << id << " t = " << s.time << " s " << s.variable << ": uavdyn " << ours
                                 << ", tools' envelope of differences [" << lo << ", " << hi << "]";
  }
  for (const auto& [name, excess] : w.excess) {
    std::cout << id << " " << name << ": outside envelope " << excess << " (tolerance " << w.tolerance[name]
              << "), |uavdyn - mean| " << w.from_mean[name];
    if (w.excused.count(name) && w.excused[name] > 0) {
      std::cout << "; EXCUSED samples beyond the tolerance by up to " << w.excused[name];
    }
    std::cout << "\n";
  }
  return w;
}

}  // namespace uavdyn::test::nesc
