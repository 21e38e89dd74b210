#pragma once
/// @file
/// The outcome of one reference check of `uavdyn verify` (uavdyn/verify/checks.hpp): a check
/// compares many quantities with a published reference, each to its own stated tolerance, and
/// reports the comparison that came closest to (or furthest past) its tolerance.

#include <cstddef>
#include <string>
#include <vector>

#include "uavdyn/core/record.hpp"

namespace uavdyn {

/// The result of one reference check.
struct CheckResult {
  std::string id;         ///< the check's name, e.g. "nesc.Atmos_01", "atmosphere.us1976_pdas"
  std::string reference;  ///< the published reference it compares with
  /// The quantity of the worst comparison (the largest distance / tolerance), with its unit and
  /// where it was compared: e.g. "altitudeMsl_ft at t = 30 s".
  std::string quantity;
  double worst = 0.0;      ///< its distance from the reference (the quantity's unit; >= 0)
  double tolerance = 0.0;  ///< its tolerance (same unit)
  std::size_t compared = 0;  ///< how many values were compared
  std::size_t failed = 0;    ///< how many of them were outside their tolerance
  /// How many more were outside their tolerance but excused: known differences, each with its
  /// reason in the check's own report (uavdyn/verify/nesc.hpp); they do not fail the check.
  std::size_t excused = 0;
  /// "" when the check ran; otherwise why it could not (a missing or corrupt file: the file, the
  /// line and the rule). A check that could not run has not passed.
  std::string error;

  /// True when the check ran, compared something and every value was inside its tolerance.
  bool passed() const { return error.empty() && compared > 0 && failed == 0; }
};

/// `result` as a record: id, reference, quantity, worst, tolerance, compared, failed, excused,
/// passed and error (null when the check ran).
Record to_record(const CheckResult& result);

/// The records of `results`, in order, under "checks", with "passed" (all of them passed) and
/// "failed" (the ids of those that did not).
Record to_record(const std::vector<CheckResult>& results);

}  // namespace uavdyn
