#pragma once
/// @file
/// Every reference check that ships with uavdyn (`uavdyn verify`): the NESC check-cases
/// (uavdyn/verify/nesc.hpp), the atmosphere, geodesy and Beard & McLain tables
/// (uavdyn/verify/table_checks.hpp). A check is named "<group>.<name>": "nesc.Atmos_01",
/// "atmosphere.us1976_pdas", "geodesy.wgs84_geographiclib", "beard_mclain.mavsim_chap4".

#include <functional>
#include <string>
#include <vector>

#include "uavdyn/verify/check_result.hpp"
#include "uavdyn/verify/verify_data.hpp"

namespace uavdyn {

/// One check: its name, its reference and how to run it.
struct VerifyCheck {
  std::string id;         ///< "nesc.Atmos_01"
  std::string reference;  ///< the published reference
  std::string title;      ///< what is compared, in a few words
  std::function<CheckResult(const VerifyData&)> run;  ///< never throws for bad data (CheckResult::error)
};

/// The checks, in the order `uavdyn verify` runs them.
const std::vector<VerifyCheck>& verify_checks();

/// The checks that `names` select, in the order of verify_checks(), each once: a name is a check's
/// id ("nesc.Atmos_01"), its part after the group ("Atmos_01", any letter case) or a group
/// ("nesc", "atmosphere", "geodesy", "beard_mclain"). No names: every check. Throws ConfigError
/// "unknown check 'x' (did you mean 'y'?); checks: ..." for a name that selects nothing.
std::vector<VerifyCheck> select_verify_checks(const std::vector<std::string>& names);

/// Runs `checks` on `data`, in order.
std::vector<CheckResult> run_verify_checks(const std::vector<VerifyCheck>& checks, const VerifyData& data);

}  // namespace uavdyn
