// Reading back the CSV logs of CsvLogWriter (csv_log.cpp): header, rows, status line.

#include "uavdyn/io/csv_log_reader.hpp"

#include <fmt/format.h>
#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>
#include <unordered_map>

#include "uavdyn/core/error.hpp"
#include "uavdyn/core/printable.hpp"
#include "uavdyn/io/input_file.hpp"

namespace uavdyn {

namespace {

constexpr std::string_view kStatusPrefix = "# status: ";
constexpr std::size_t kMaxQuoted = 40;

[[noreturn]] void fail(const std::string& name, std::size_t line, const std::string& reason) {
  throw ConfigError(fmt::format("{}:{}: {}", name, line, reason));
}

/// The field as a double, or false. Finite numbers as std::from_chars reads them (what fmt's "{}"
/// writes reads back to the same double); non-finite values only as fmt spells them.
bool parse_field(std::string_view field, double& value) {
  const char* const last = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), last, value, std::chars_format::general);
  if (field.empty() || ec != std::errc() || ptr != last) {
    return false;
  }
  return std::isfinite(value) || field == "nan" || field == "-nan" || field == "inf" || field == "-inf";
}

/// Splits the header into names, each non-empty and unique.
std::vector<std::string> parse_header(std::string_view header, const std::string& name) {
  if (header.empty() || header.front() == '#') {
    fail(name, 1, "no header line naming the columns (expected e.g. 'time_s,lat_deg,...')");
  }
  std::vector<std::string> names;
  std::unordered_map<std::string_view, std::size_t> seen;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t comma = header.find(',', pos);
    const std::string_view column = header.substr(pos, comma == std::string_view::npos ? comma : comma - pos);
    const std::size_t number = names.size() + 1;
    if (column.empty()) {
      fail(name, 1, fmt::format("column {} of the header is empty: every column needs a name", number));
    }
    if (const auto it = seen.find(column); it != seen.end()) {
      fail(name, 1,
           fmt::format("column {} '{}' has the name of column {}: column names must be unique", number,
                       printable(column, kMaxQuoted), it->second));
    }
    seen.emplace(column, number);
    names.emplace_back(column);
    if (comma == std::string_view::npos) {
      return names;
    }
    pos = comma + 1;
  }
}

/// Appends the fields of one row to `values`; the row must have exactly `names.size()` fields.
void parse_row(std::string_view line, std::size_t line_no, const std::vector<std::string>& names,
               const std::string& name, std::vector<double>& values) {
  const std::size_t first = values.size();
  std::size_t pos = 0;
  std::size_t count = 0;
  for (;;) {
    const std::size_t comma = line.find(',', pos);
    const std::string_view field = line.substr(pos, comma == std::string_view::npos ? comma : comma - pos);
    ++count;
    if (count <= names.size()) {
      double v = 0.0;
      if (!parse_field(field, v)) {
        fail(name, line_no,
             fmt::format("column {} ({}) = '{}': not a number (expected a number as the log writer writes it: "
                         "'.' decimal point, no blanks; nan, -nan, inf, -inf)",
                         count, printable(names[count - 1], kMaxQuoted), printable(field, kMaxQuoted)));
      }
      values.push_back(v);
    }
    if (comma == std::string_view::npos) {
      break;
    }
    pos = comma + 1;
  }
  if (count != names.size()) {
    values.resize(first);
    fail(name, line_no, fmt::format("{} values, the header names {} columns", count, names.size()));
  }
}

}  // namespace

CsvLog parse_csv_log(const std::string& text, const std::string& name) {
  CsvLog log;
  bool have_status = false;
  std::size_t line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size() || line_no == 0) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    std::string_view line(text.data() + pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') {
      line.remove_suffix(1);
    }
    if (have_status) {
      fail(name, line_no, "a line after the status line: '# status: REASON: MESSAGE' must be the last line");
    }
    if (line_no == 1) {
      log.column_names = parse_header(line, name);
      continue;
    }
    if (line.empty()) {
      fail(name, line_no, "a blank line among the rows");
    }
    if (line.front() == '#') {
      if (line.substr(0, kStatusPrefix.size()) != kStatusPrefix) {
        fail(name, line_no,
             fmt::format("'{}': a comment among the rows: only the last line, '# status: REASON: MESSAGE', may "
                         "be a comment",
                         printable(line, kMaxQuoted)));
      }
      const std::string_view status = line.substr(kStatusPrefix.size());
      const std::size_t colon = status.find(": ");
      if (colon == 0 || colon == std::string_view::npos) {
        fail(name, line_no, fmt::format("'{}': expected '# status: REASON: MESSAGE'", printable(line, kMaxQuoted)));
      }
      log.reason = status.substr(0, colon);
      log.message = status.substr(colon + 2);
      have_status = true;
      continue;
    }
    parse_row(line, line_no, log.column_names, name, log.values);
    ++log.rows;
  }
  if (!have_status) {
    fail(name, line_no + 1,
         "no '# status: REASON: MESSAGE' line at the end: not a complete uavdyn sim log (was the run "
         "interrupted?)");
  }
  return log;
}

CsvLog read_csv_log(const std::string& path) {
  return parse_csv_log(read_input_file(path, kMaxCsvLogBytes), path);
}

}  // namespace uavdyn
