// Record -> JSON.
#include "record_json.hpp"

#include <type_traits>

namespace uavdyn::cli {

namespace {

nlohmann::ordered_json value_json(const RecordValue& value) {
  return std::visit(
      [](const auto& v) -> nlohmann::ordered_json {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, RecordNull>) {
          return nullptr;
        } else if constexpr (std::is_same_v<T, Record>) {
          return to_json(v);
        } else if constexpr (std::is_same_v<T, std::vector<Record>>) {
          nlohmann::ordered_json list = nlohmann::ordered_json::array();
          for (const Record& r : v) {
            list.push_back(to_json(r));
          }
          return list;
        } else if constexpr (std::is_same_v<T, RecordMatrix>) {
          nlohmann::ordered_json rows = nlohmann::ordered_json::array();
          for (const std::vector<double>& row : v) {
            rows.push_back(row);
          }
          return rows;
        } else {
          return v;  // bool, integer, number, string, list of numbers or of names
        }
      },
      value.value);
}

}  // namespace

nlohmann::ordered_json to_json(const Record& record) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [name, value] : record.fields()) {
    j[name] = value_json(value);
  }
  return j;
}

}  // namespace uavdyn::cli
