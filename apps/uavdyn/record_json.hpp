#pragma once
// The CLI's JSON of a result: the library's record (uavdyn/core/record.hpp) written as it is, the
// one serializer of every `--json` output.
#include <nlohmann/json.hpp>

#include "uavdyn/core/record.hpp"

namespace uavdyn::cli {

/// `record` as a JSON object with its fields in order: null, bool, integer, number (a non-finite
/// number is written as null, as nlohmann::json does), string, list of numbers or names, matrix
/// (a list of rows), nested object, list of objects.
nlohmann::ordered_json to_json(const Record& record);

}  // namespace uavdyn::cli
