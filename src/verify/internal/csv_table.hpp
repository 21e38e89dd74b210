#pragma once
// The reference digests of the verify checks: small comma-separated tables with a header line,
// read whole, every error naming the file and the line ("file:line: ...").
#include <cstddef>
#include <string>
#include <vector>

namespace uavdyn::verify_detail {

/// A table: the header's names and the rows, each with its line number in the file.
struct CsvTable {
  std::string file;
  std::vector<std::string> header;
  struct Row {
    std::size_t line = 0;
    std::vector<std::string> cells;
  };
  std::vector<Row> rows;

  /// The index of column `name`; throws ConfigError "file:1: no column 'name' (columns: ...)".
  std::size_t column(const std::string& name) const;
  /// The number in `row` at `column`: throws ConfigError "file:line: column = 'text': not a number"
  /// for a cell that is not a whole finite number (and "... missing" for a row too short).
  double number(const Row& row, std::size_t column) const;
  /// Like number(), but an empty cell is "no value" (returns false, leaves `out`).
  bool optional_number(const Row& row, std::size_t column, double& out) const;
  /// The text in `row` at `column` (ConfigError for a row too short).
  const std::string& text(const Row& row, std::size_t column) const;
};

/// Reads `path`: the first line is the header; blank lines and lines starting with '#' are
/// skipped. Throws ConfigError "path: cannot be read" (missing, a folder, unreadable),
/// "path: empty (no header line)", "path:line: N fields, the header has M" and for a file of over
/// 16 MiB.
CsvTable read_csv_table(const std::string& path);

}  // namespace uavdyn::verify_detail
