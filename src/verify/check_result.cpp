// Records of the verify checks (uavdyn/verify/check_result.hpp).

#include "uavdyn/verify/check_result.hpp"

namespace uavdyn {

Record to_record(const CheckResult& r) {
  Record rec;
  rec.add("id", r.id)
      .add("reference", r.reference)
      .add("quantity", r.quantity)
      .add("worst", finite_or_null(r.worst))
      .add("tolerance", finite_or_null(r.tolerance))
      .add("compared", static_cast<std::int64_t>(r.compared))
      .add("failed", static_cast<std::int64_t>(r.failed))
      .add("excused", static_cast<std::int64_t>(r.excused))
      .add("passed", r.passed());
  rec.add("error", r.error.empty() ? RecordValue(RecordNull{}) : RecordValue(r.error));
  return rec;
}

Record to_record(const std::vector<CheckResult>& results) {
  std::vector<Record> checks;
  std::vector<std::string> failed;
  for (const CheckResult& r : results) {
    checks.push_back(to_record(r));
    if (!r.passed()) {
      failed.push_back(r.id);
    }
  }
  Record rec;
  rec.add("passed", failed.empty() && !results.empty()).add("failed", failed).add("checks", std::move(checks));
  return rec;
}

}  // namespace uavdyn
