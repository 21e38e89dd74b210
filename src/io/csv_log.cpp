#include "uavdyn/io/csv_log.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fmt/format.h>
#include <iterator>
#include <stdexcept>

#include "uavdyn/io/output_file.hpp"

namespace uavdyn {

CsvLogWriter::CsvLogWriter(std::string path, const std::vector<std::string>& columns,
                           const std::vector<std::string>& inputs)
    : out_(std::make_unique<OutputFile>(std::move(path), inputs)), columns_(columns.size()) {
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    header += (i ? "," : "") + columns[i];
  }
  header += '\n';
  std::fputs(header.c_str(), out_->stream());
  line_.reserve(columns_ * 24);
}

CsvLogWriter::~CsvLogWriter() = default;

void CsvLogWriter::write_row(const double* row) {
  line_.clear();
  for (std::size_t i = 0; i < columns_; ++i) {
    if (i) {
      line_ += ',';
    }
    fmt::format_to(std::back_inserter(line_), "{}", row[i]);
  }
  line_ += '\n';
  if (std::fwrite(line_.data(), 1, line_.size(), out_->stream()) != line_.size()) {
    // A full disk or a file-size limit: stop now rather than fly the rest of the run for nothing.
    throw std::runtime_error(fmt::format("cannot write the output file '{}': writing failed: {}", out_->path(),
                                         std::strerror(errno)));
  }
}

void CsvLogWriter::write_status(const std::string& reason, const std::string& message) {
  std::string text = message;
  for (char& c : text) {
    if (c == '\n' || c == '\r') {
      c = ' ';  // one status line, whatever the message holds
    }
  }
  std::fprintf(out_->stream(), "# status: %s: %s\n", reason.c_str(), text.c_str());
}

void CsvLogWriter::finish(const std::string& reason, const std::string& message) {
  write_status(reason, message);
  out_->commit();
}

std::string CsvLogWriter::keep_partial(const std::string& reason, const std::string& message) {
  write_status(reason, message);
  return out_->keep_partial();
}

}  // namespace uavdyn
