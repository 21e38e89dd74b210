#pragma once
/// @file
/// Reading back a CSV log written by CsvLogWriter (uavdyn/io/csv_log.hpp), e.g. by `uavdyn sim`:
/// a header line naming the columns, one row of numbers per sample, and a last line
/// "# status: REASON: MESSAGE" saying how the run ended.
///
/// The reader is strict: it accepts what the writer writes and nothing it would not. Each field
/// is a number in the C locale as std::from_chars reads it ('.' decimal point, optional exponent,
/// no leading '+', no blanks); the non-finite values are accepted exactly as fmt writes them,
/// `nan`, `-nan`, `inf` and `-inf`, and no other spelling ("NaN", "infinity", "1e999"). A line
/// may end in "\r\n". Every problem is a ConfigError "<name>:<line>: <reason>", the line counted
/// from 1: no header, an empty or duplicate column name, a row of the wrong width, a field that
/// is not a number, a blank or comment line among the rows, no status line, anything after it.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace uavdyn {

/// A CSV log in memory.
struct CsvLog {
  std::vector<std::string> column_names;  ///< the header's names, in file order
  /// The rows, row-major: values[row * column_names.size() + column].
  std::vector<double> values;
  std::size_t rows = 0;  ///< number of rows (samples)
  std::string reason;    ///< REASON of the status line ("completed", "ground", ...)
  std::string message;   ///< MESSAGE of the status line (may be empty)
};

/// Parses the text of a CSV log (format above).
/// @param text the whole file
/// @param name what the messages call the text, in the place of a file name
/// Throws ConfigError "<name>:<line>: <reason>".
CsvLog parse_csv_log(const std::string& text, const std::string& name);

/// The largest CSV log read_csv_log reads: 1 GiB. A log is larger than the other inputs
/// (kMaxInputFileBytes): 100,000 samples of a closed-loop flight's ~75 columns are about 160 MB,
/// and the replay, the plots and Python read such logs. 1 GiB of text is some 50 million values
/// (about 400 MB parsed); docs/limits.md.
inline constexpr std::uintmax_t kMaxCsvLogBytes = std::uintmax_t{1} << 30;

/// Reads the CSV log file `path` through read_input_file (uavdyn/io/input_file.hpp: regular files
/// only, at most kMaxCsvLogBytes) and parses it with parse_csv_log.
/// Throws ConfigError "<path>: file not found" (and read_input_file's other reasons) or
/// "<path>:<line>: <reason>".
CsvLog read_csv_log(const std::string& path);

}  // namespace uavdyn
