#pragma once
/// @file
/// The NASA NESC atmospheric check-cases (NASA/TM-2015-218675, "Check-Cases for Verification of
/// 6-Degree-of-Freedom Flight Vehicle Simulations"): each case's scenario (examples/nesc/) is
/// flown and compared, at the sampled times, with the published trajectories of the six
/// simulation tools through the case's digest (reference/nesc/<id>_samples.csv, made from
/// ../shared/refdata/nesc_checkcases/samples/: per time and variable the tools' mean, min, max,
/// spread and each tool's value). uavdyn's value must lie inside the envelope of the tools (their
/// min..max at that time), widened by the variable's tolerance (nesc_variable_rules(): the digits
/// the tools print, the cases where they all agree), plus the effect of the tools' own gas
/// constant (the scenario is flown a second time with R = 287.0526 J/(kg K); the difference
/// between the two flights is added to the tolerance).
///
/// The F-16 cases (11 to 16) have rules of their own (nesc_variable_rules(NescRuleSet::f16)), and
/// in the closed-loop ones (13 to 16) the tolerance also holds the effect of the controller's
/// sample-and-hold and of the step, estimated by Richardson from a third flight at half the step
/// (2 |x(h) - x(h/2)|). Known differences that are not explained yet are excused samples
/// (NescCase::excuses, each with its reason): compared and reported (NescComparison::excused,
/// CheckResult::excused), not failed.
///
/// A case is one entry of nesc_cases() (id, scenario file, digest, rules, excuses).
/// tests/reference/test_nesc.cpp and `uavdyn verify` both run compare_nesc_case.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "uavdyn/io/scenario.hpp"
#include "uavdyn/verify/check_result.hpp"
#include "uavdyn/verify/verify_data.hpp"

namespace uavdyn {

/// The tolerance table a case is compared with.
enum class NescRuleSet {
  ballistic,  ///< cases 1 to 10: spheres, bricks and cannonballs
  f16,        ///< cases 11 to 16: the F-16 flown from its DAVE-ML package with its control law
};

/// Samples of a case that are compared and reported but not held to their tolerance.
struct NescExcuse {
  std::string variable;  ///< a NESC variable, or "aero_body" for the six aerodynamic loads
  double from_s = 0.0;   ///< the samples at from_s <= t <= to_s
  double to_s = 0.0;
  std::string reason;    ///< why (a known difference, and what is known of it)
};

/// One check-case: its NESC id, its scenario (relative to VerifyData::nesc_dir) and its digest
/// (relative to VerifyData::reference_dir).
struct NescCase {
  std::string id;        ///< "Atmos_01"
  std::string scenario;  ///< "atmos_01_dropped_sphere.yaml"
  std::string samples;   ///< "nesc/Atmos_01_samples.csv"
  std::string title;     ///< "dropped sphere, no drag"
  NescRuleSet rules = NescRuleSet::ballistic;
  /// Add the step's effect (a flight at half the step, Richardson): the closed-loop cases.
  bool step_effect = false;
  std::vector<NescExcuse> excuses;
};

/// The check-cases that ship with uavdyn, in NESC order (Atmos_01 .. Atmos_16; NASA published
/// no case 14).
const std::vector<NescCase>& nesc_cases();

/// How a NESC variable is computed from a uavdyn log column, and how closely it must agree.
struct NescVariableRule {
  std::string column;      ///< the uavdyn log column (uavdyn/sim/log_columns.hpp)
  double scale = 1.0;      ///< NESC value = uavdyn value / scale (unit conversion)
  double tolerance = 0.0;  ///< added on both sides of the tools' envelope, in NESC units
  bool angle = false;      ///< compared modulo 360 deg
  double relative = 0.0;   ///< further tolerance, relative to uavdyn's value
  std::string reason;      ///< why this tolerance
};

/// The rules by NESC variable name (e.g. "altitudeMsl_ft"); variables of a digest without a rule
/// are not compared (the tools' ECEF positions, which the geodetic ones cover).
const std::map<std::string, NescVariableRule>& nesc_variable_rules(NescRuleSet set = NescRuleSet::ballistic);

/// One row of a digest: the tools' values of one variable at one time.
struct NescSample {
  double time = 0.0;          ///< s
  std::string variable;       ///< NESC name, with its unit: "altitudeMsl_ft"
  double mean = 0.0;          ///< the tools' mean (NaN when none printed)
  std::vector<double> sims;   ///< the tools that output the variable
  std::size_t line = 0;       ///< its line in the digest
};

/// Reads a digest (header time_s,variable,n_sims,mean,min,max,spread,sim_01..). Throws ConfigError
/// "file:line: ..." for a missing file, a wrong header, a field that is not a number, a row whose
/// n_sims does not match its tools' values, or a time that is negative or not finite.
std::vector<NescSample> read_nesc_samples(const std::string& path);

/// A compared value outside its tolerance.
struct NescMiss {
  double time = 0.0;       ///< s
  std::string variable;    ///< NESC name
  double uavdyn = 0.0;     ///< uavdyn's value (NESC units)
  double lo = 0.0, hi = 0.0;  ///< uavdyn minus each tool: the smallest and the largest
  double excess = 0.0;     ///< distance outside the envelope (NESC units)
  double tolerance = 0.0;  ///< its tolerance (NESC units)
  std::string reason;      ///< why it is excused ("" for a miss)
};

/// The comparison of one case.
struct NescComparison {
  CheckResult check;                 ///< the summary: worst distance outside the envelope / tolerance
  std::vector<NescMiss> misses;      ///< every value outside its tolerance, excused ones aside
  std::vector<NescMiss> excused;     ///< every excused value outside its tolerance, with its reason
  /// Per variable: the worst distance outside the envelope and the worst |uavdyn - tools' mean|.
  std::map<std::string, double> worst_excess, worst_from_mean;
};

/// Flies `scenario` as `uavdyn sim` does (assembly/scenario_flight.hpp: its start and its
/// controller), twice: as given and with the tools' gas constant (and a third time at half the
/// step with c.step_effect), and compares it with `samples`. The aerodynamic loads at the time of
/// a step of the scenario's controller (controller.commands, cross_track.offsets) are excused: the
/// loads jump with the surfaces there, and the tools sample that instant on either side.
/// A sample time the flight did not log, or a flight that does not complete, is reported in
/// check.error (the check does not pass). Throws ConfigError when the scenario's atmosphere is not
/// the U.S. 1976 standard one (every NESC case uses it).
NescComparison compare_nesc(const NescCase& c, const Scenario& scenario, const std::vector<NescSample>& samples);

/// compare_nesc with the case's scenario and digest read from `data`. A file that cannot be read
/// (missing, corrupt) is reported in check.error, not thrown.
NescComparison compare_nesc_case(const NescCase& c, const VerifyData& data);

}  // namespace uavdyn
