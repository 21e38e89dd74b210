// The list of `uavdyn verify`'s checks and their selection by name (uavdyn/verify/checks.hpp).

#include "uavdyn/verify/checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <optional>

#include "uavdyn/core/closest_name.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/core/printable.hpp"
#include "uavdyn/verify/nesc.hpp"
#include "uavdyn/verify/table_checks.hpp"

namespace uavdyn {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return s;
}

std::string group_of(const std::string& id) { return id.substr(0, id.find('.')); }

std::string short_of(const std::string& id) { return id.substr(id.find('.') + 1); }

}  // namespace

const std::vector<VerifyCheck>& verify_checks() {
  static const std::vector<VerifyCheck> checks = [] {
    std::vector<VerifyCheck> out;
    for (const NescCase& c : nesc_cases()) {
      out.push_back({"nesc." + c.id, "NASA/TM-2015-218675", "NESC " + c.id + ": " + c.title,
                     [c](const VerifyData& data) { return compare_nesc_case(c, data).check; }});
    }
    out.push_back({"atmosphere.us1976_pdas", "U.S. Standard Atmosphere 1976, PDAS table",
                   "US 1976 atmosphere, -2..84 km", check_us1976_atmosphere});
    out.push_back({"geodesy.wgs84_geographiclib", "GeographicLib CartConvert", "WGS-84 geodetic <-> ECEF",
                   check_wgs84_geodesy});
    out.push_back({"beard_mclain.mavsim_chap4", "Beard & McLain mavsim chap4_check.py",
                   "Aerosonde forces, moments and derivatives", check_beard_mclain_chap4});
    return out;
  }();
  return checks;
}

std::vector<VerifyCheck> select_verify_checks(const std::vector<std::string>& names) {
  const std::vector<VerifyCheck>& all = verify_checks();
  if (names.empty()) {
    return all;
  }
  std::vector<bool> chosen(all.size(), false);
  for (const std::string& name : names) {
    const std::string want = lower(name);
    bool any = false;
    for (std::size_t i = 0; i < all.size(); ++i) {
      const std::string& id = all[i].id;
      if (want == lower(id) || want == lower(short_of(id)) || want == lower(group_of(id))) {
        chosen[i] = true;
        any = true;
      }
    }
    if (!any) {
      std::vector<std::string> candidates;
      for (const VerifyCheck& c : all) {
        candidates.push_back(c.id);
        candidates.push_back(short_of(c.id));
        if (std::find(candidates.begin(), candidates.end(), group_of(c.id)) == candidates.end()) {
          candidates.push_back(group_of(c.id));
        }
      }
      std::vector<std::string> groups, ids;
      for (const VerifyCheck& c : all) {
        ids.push_back(c.id);
        if (std::find(groups.begin(), groups.end(), group_of(c.id)) == groups.end()) {
          groups.push_back(group_of(c.id));
        }
      }
      std::string hint;
      if (const std::optional<std::string> guess = find_closest_name(name, candidates)) {
        hint = fmt::format(" (did you mean '{}'?)", *guess);
      }
      throw ConfigError(fmt::format("unknown check '{}'{}; groups: {}; checks: {}", printable(name), hint,
                                    fmt::join(groups, ", "), fmt::join(ids, ", ")));
    }
  }
  std::vector<VerifyCheck> out;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (chosen[i]) {
      out.push_back(all[i]);
    }
  }
  return out;
}

std::vector<CheckResult> run_verify_checks(const std::vector<VerifyCheck>& checks, const VerifyData& data) {
  std::vector<CheckResult> out;
  out.reserve(checks.size());
  for (const VerifyCheck& c : checks) {
    out.push_back(c.run(data));
  }
  return out;
}

}  // namespace uavdyn
