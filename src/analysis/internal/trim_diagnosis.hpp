#pragma once
// Whether a trim's last iterate is a good trim, and if not why, in words.
#include <string>

#include "analysis/internal/trim_point.hpp"
#include "uavdyn/analysis/trim.hpp"
#include "uavdyn/dynamics/model.hpp"

namespace uavdyn::internal {

struct TrimVerdict {
  bool ok = false;
  std::string message;
};

/// Checks, in order (docs/models.md, "Trim"): the flight-path geometry, the bank, the stall, each
/// free control against its limits, the throttle at its least thrust, the residual.
/// `solver_status` is Eigen's LevenbergMarquardtSpace::Status.
TrimVerdict diagnose_trim(const Model& model, const TrimSpec& spec, const TrimResult& result, const TrimPoint& point,
                          double tolerance, int solver_status);

}  // namespace uavdyn::internal
