// Record -> dict.
#include "record_dict.hpp"

#include <pybind11/stl.h>

#include <type_traits>

namespace uavdyn::python {

namespace {

py::object value_object(const RecordValue& value) {
  return std::visit(
      [](const auto& v) -> py::object {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, RecordNull>) {
          return py::none();
        } else if constexpr (std::is_same_v<T, Record>) {
          return to_dict(v);
        } else if constexpr (std::is_same_v<T, std::vector<Record>>) {
          py::list list;
          for (const Record& r : v) {
            list.append(to_dict(r));
          }
          return list;
        } else {
          return py::cast(v);  // bool, int, float, str, list of numbers or names, list of rows
        }
      },
      value.value);
}

}  // namespace

py::dict to_dict(const Record& record) {
  py::dict d;
  for (const auto& [name, value] : record.fields()) {
    d[py::str(name)] = value_object(value);
  }
  return d;
}

}  // namespace uavdyn::python
