#pragma once
/// @file
/// The entry functions of the fuzz targets (fuzz/fuzz_*.cpp), one per reader of uavdyn. The
/// libFuzzer targets and the regression test tests/unit/io/test_fuzz_regressions.cpp both call
/// them, so that an input that once crashed a fuzzer runs through exactly the same code in the
/// normal suite.
///
/// Each function feeds one input to its reader and returns what happened: the input loaded, or
/// the reader refused it with the exception its API documents (uavdyn::ConfigError). Anything else
/// (another exception, a crash, a sanitizer report, a broken invariant of the result, which calls
/// std::abort) is a finding, and is left to escape.

#include <string>
#include <string_view>

namespace uavdyn::fuzz {

/// What one input did.
struct Outcome {
  bool loaded = false;  ///< the reader accepted the input (and the model, where one is built, was built)
  std::string error;    ///< the ConfigError's message when it did not
};

/// load_scenario_from_string(input, "fuzz.yaml") (uavdyn/io/scenario_text.hpp), then, when the
/// scenario loads, build_model (uavdyn/assembly/build_model.hpp): the vehicle, the environment and the
/// assembly of the Model.
Outcome feed_scenario(std::string_view input);

/// load_vehicle_from_string(input, "fuzz.yaml") (every aerodynamics and propulsion kind), then a
/// Model of that vehicle in the default environment of a Scenario (build_model).
Outcome feed_airframe(std::string_view input);

/// io_detail::parse_control_table (src/io/internal/sections.hpp), the reader of the `table`
/// events' CSV files, twice: for a surface (degrees) and for the throttle (as is). When it loads,
/// checks that the times are finite and strictly increasing, and evaluates the ControlTimeline of
/// the table, when it validates, at every breakpoint and half-way between them: each command must
/// be finite.
Outcome feed_control_table(std::string_view input);

/// The CLI's line filters (apps/uavdyn/line_reader.hpp, run_triple_filter) over the input, once
/// for each of geo2ecef, ecef2geo, geo2ned and ned2geo (the conversions of cmd_geo.cpp; the NED
/// origin at 45 deg N, 7 deg E, 100 m). Loaded when every line of every filter converted; the
/// error is the filters' messages otherwise.
Outcome feed_geodesy_lines(std::string_view input);

/// parse_csv_log(input, "fuzz.csv") (uavdyn/io/csv_log_reader.hpp); when it loads, checks that
/// values.size() == rows * column_names.size().
Outcome feed_csv_log(std::string_view input);

}  // namespace uavdyn::fuzz
