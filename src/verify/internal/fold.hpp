#pragma once
// Folding one comparison into a CheckResult (uavdyn/verify/check_result.hpp).
#include <cmath>
#include <limits>
#include <string>

#include "uavdyn/verify/check_result.hpp"

namespace uavdyn::verify_detail {

/// distance / tolerance, with a NaN distance (or a positive distance at tolerance 0) as infinity.
inline double badness(double distance, double tolerance) {
  if (std::isnan(distance)) {
    return std::numeric_limits<double>::infinity();
  }
  if (tolerance > 0.0) {
    return distance / tolerance;
  }
  return distance > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
}

/// Counts one comparison in `result` (failed unless distance <= tolerance, NaN failing) and makes
/// it the worst when its distance / tolerance is larger than the worst's so far (the first one
/// always; ties keep the earlier). `quantity()` names it and is called only then.
template <class Describe>
void fold(CheckResult& result, double distance, double tolerance, Describe&& quantity) {
  const bool first = result.compared == 0;
  ++result.compared;
  if (!(distance <= tolerance)) {
    ++result.failed;
  }
  if (first || badness(distance, tolerance) > badness(result.worst, result.tolerance)) {
    result.worst = distance;
    result.tolerance = tolerance;
    result.quantity = quantity();
  }
}

}  // namespace uavdyn::verify_detail
