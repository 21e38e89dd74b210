#pragma once
// Python's dicts of results: the library's record (uavdyn/core/record.hpp) converted as it is,
// the one converter behind every to_dict() (the same names and values as the CLI's --json).
#include "bindings.hpp"
#include "uavdyn/core/record.hpp"

namespace uavdyn::python {

/// `record` as a dict in its order: null -> None, bool, int, float (NaN and inf kept), str, a
/// list of numbers or names -> list, a matrix -> a list of rows (lists), a nested record -> dict,
/// a list of records -> a list of dicts.
py::dict to_dict(const Record& record);

}  // namespace uavdyn::python
