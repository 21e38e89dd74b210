#pragma once
/// @file
/// Writes a simulation log as CSV through an OutputFile (uavdyn/io/output_file.hpp): a regular
/// file is written under a unique temporary name and renamed into place only by finish(), so that
/// a run that crashes or is interrupted never leaves a file that looks complete; a device or a FIFO
/// (/dev/null, a pipe to another program) is written directly and never replaced. The last line is
/// a comment "# status: REASON: MESSAGE" saying how the run ended.

#include <memory>
#include <string>
#include <vector>

namespace uavdyn {

class OutputFile;

class CsvLogWriter {
 public:
  /// Opens the output and writes the header. Throws std::runtime_error naming the file and the
  /// reason when it cannot be written (see OutputFile), or when `path` is one of `inputs`.
  CsvLogWriter(std::string path, const std::vector<std::string>& columns,
               const std::vector<std::string>& inputs = {});
  ~CsvLogWriter();
  CsvLogWriter(const CsvLogWriter&) = delete;
  CsvLogWriter& operator=(const CsvLogWriter&) = delete;

  /// Appends one row of columns().size() values, each in the shortest form that reads back to the
  /// same double.
  void write_row(const double* row);

  /// Writes the status line, closes the file and renames it to `path`. Throws std::runtime_error
  /// when writing failed (disk full) — the partial file is then removed.
  void finish(const std::string& reason, const std::string& message);

  /// Writes the status line of a run that did not end by itself ("# status: interrupted: ...") and
  /// leaves the log as `<path>.partial`, never under `path`. Returns the name it left.
  std::string keep_partial(const std::string& reason, const std::string& message);

  std::size_t column_count() const { return columns_; }

 private:
  void write_status(const std::string& reason, const std::string& message);

  std::unique_ptr<OutputFile> out_;
  std::size_t columns_ = 0;
  std::string line_;
};

}  // namespace uavdyn
