#pragma once
// Input helpers of the CLI line filters (geo2ecef, ecef2geo, geo2ned, ned2geo) and of frames-demo:
// reading a line of bounded length, splitting it into fields, strict number parsing, the accepted
// geodetic ranges, and the loop that reads standard input line by line, reports each bad line and
// goes on (CONVENTIONS: Errors).
#include <array>
#include <cstddef>
#include <cstdio>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "uavdyn/frames/geodetic_range.hpp"

namespace uavdyn::cli {

/// The geodetic ranges accepted on input and produced on output: the library's
/// (uavdyn/frames/geodetic_range.hpp), which the Python functions check too, so that both agree.
/// The height range is where uavdyn::calc_geodetic is accurate to 1e-8 m; its slack keeps a point
/// on the boundary after a round trip (geo2ecef | ecef2geo | geo2ecef).
inline constexpr double kMinLat_deg = GeodeticRange::kMinLat_deg;
inline constexpr double kMaxLat_deg = GeodeticRange::kMaxLat_deg;
inline constexpr double kMinLon_deg = GeodeticRange::kMinLon_deg;
inline constexpr double kMaxLon_deg = GeodeticRange::kMaxLon_deg;
inline constexpr double kMinHeight_m = GeodeticRange::kMinHeight_m;
inline constexpr double kMaxHeight_m = GeodeticRange::kMaxHeight_m;
inline constexpr double kHeightSlack_m = GeodeticRange::kHeightSlack_m;

/// Three numbers of one input or output line, in the order of the columns.
using Triple = std::array<double, 3>;
/// Names (with units) of the three columns, used in messages, e.g. {"lat_deg", "lon_deg", "h_m"}.
using ColumnNames = std::array<const char*, 3>;

/// Longest input line a filter reads (bytes, without its newline): 64 KiB, a thousand times the
/// longest line of three numbers. A longer line is reported as too long and skipped to its newline
/// without being stored, so that memory stays bounded whatever the input.
inline constexpr std::size_t kMaxLineBytes = std::size_t{64} << 10;
/// How far a filter skips an over-long line looking for its newline (bytes) before it gives up and
/// stops reading: 64 MiB, the input-file limit (uavdyn/core/limits.hpp). Input with no newline in
/// 64 MiB is not lines of text (/dev/zero, a disk image), and skipping it would never end.
inline constexpr std::size_t kMaxSkipBytes = std::size_t{64} << 20;

/// The outcome of read_line.
enum class LineRead {
  line,      ///< a line was read (its newline removed; the last line may lack one)
  too_long,  ///< the line was longer than the limit: skipped to its newline; only its start kept
  no_end,    ///< no newline within the skip limit: the reader stopped in the middle of the line
  end,       ///< end of input (or a read error: check the stream's badbit), nothing read
};

/// Reads one line of `in` into `line`, keeping at most `max_line_bytes` bytes of it. Every byte is
/// kept as it is (NUL, CR and invalid UTF-8 included); only '\n' ends a line.
/// @param max_line_bytes longest line returned as LineRead::line (bytes)
/// @param max_skip_bytes longest line skipped as LineRead::too_long; a longer one is no_end (bytes)
LineRead read_line(std::istream& in, std::string& line, std::size_t max_line_bytes = kMaxLineBytes,
                   std::size_t max_skip_bytes = kMaxSkipBytes);

/// True when `line` is empty, only white space, or its first non-blank character is '#'.
bool is_blank_or_comment(std::string_view line);

/// The white-space separated fields of `line` (blanks: space, tab, CR, LF, VT, FF).
std::vector<std::string_view> split_fields(std::string_view line);

/// `text` in single quotes for a message: bytes outside printable ASCII, the quote and the
/// backslash as \xNN; cut to at most 80 characters between the quotes, with "..." after the
/// closing quote when cut.
std::string quote(std::string_view text);

/// Parses one field as a finite double, locale-independent (std::from_chars: '.' decimal point,
/// optional exponent, one optional leading '+'). The whole field must be the number.
/// @return the reason when it is not (e.g. "not a number 'abc'", "NaN/inf not allowed: 'nan'").
std::optional<std::string> parse_finite(std::string_view field, double& value);

/// Parses a line of exactly three finite numbers.
/// @return the reason when it is not, naming the field, e.g. "too few fields (got 2, need 3)" or
///         "not a number 'abc' in field 2 (lon_deg)".
std::optional<std::string> parse_triple(std::string_view line, const ColumnNames& names, Triple& values);

/// Checks a geodetic position given in degrees and metres against the accepted ranges.
/// @return the reason when it is out of range, e.g. "latitude 91 out of [-90, 90] deg".
std::optional<std::string> check_geodetic_deg(double lat_deg, double lon_deg, double h_m);

/// Checks a height produced by a conversion (m) against the same range as check_geodetic_deg.
std::optional<std::string> check_result_height(double h_m);

/// What a filter does with one parsed line: fills `out` and returns nothing, or returns the reason
/// why this line cannot be converted.
using Convert = std::function<std::optional<std::string>(const Triple& in, Triple& out)>;

/// Runs a line filter: reads `in` line by line (read_line); skips blank and comment lines; parses
/// three numbers; converts them; writes the result to `out` as three numbers in the shortest form
/// that reads back to the same double ("{}" of fmt), separated by one space. A bad line writes
/// "error: line N: REASON" to `err` (N counts every line from 1) and the filter goes on; so does a
/// line longer than kMaxLineBytes ("line too long"). Input with no newline within kMaxSkipBytes
/// stops the filter with an error, and so does a read error (badbit).
/// @return the exit status: 0 when every line was converted (empty input included), 1 otherwise.
int run_triple_filter(std::istream& in, std::FILE* out, std::FILE* err, const ColumnNames& names,
                      const Convert& convert);

}  // namespace uavdyn::cli
