#include "uavdyn/io/csv_log.hpp"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fmt/compile.h>
#include <fmt/format.h>
#include <stdexcept>

#include "uavdyn/io/output_file.hpp"

namespace uavdyn {

namespace {

/// Room for one value in fmt's "{}" form, the shortest text that reads back to the same double
/// (Dragonbox): at most 24 characters ("-2.2250738585072014e-308"; the fixed form is used only for
/// decimal exponents -5 .. 15, at most 23 characters), "inf", "-nan"; and its separator.
constexpr std::size_t kFieldChars = 32;

/// One value at p in fmt's "{}" form. A whole number of magnitude below 2^31 (a PWM, a frame
/// count, the many zeros of a log without wind or turbulence) goes the integer way: the same text
/// (the shortest form of such a double is its digits, fixed up to 1e16), at a fraction of the cost
/// of the shortest-float search (issue #19: the SITL bridge's log). -0.0 keeps the float way ("-0").
char* write_field(char* p, double v) {
  if (std::fabs(v) < 2147483648.0) {  // false for NaN
    const auto i = static_cast<std::int32_t>(v);
    if (static_cast<double>(i) == v && !(i == 0 && std::signbit(v))) {
      return fmt::format_to(p, FMT_COMPILE("{}"), i);
    }
  }
  return fmt::format_to(p, FMT_COMPILE("{}"), v);
}

}  // namespace

CsvLogWriter::CsvLogWriter(std::string path, const std::vector<std::string>& columns,
                           const std::vector<std::string>& inputs)
    : out_(std::make_unique<OutputFile>(std::move(path), inputs)), columns_(columns.size()) {
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    header += (i ? "," : "") + columns[i];
  }
  header += '\n';
  std::fputs(header.c_str(), out_->stream());
  line_.resize(columns_ * kFieldChars + 1);  // the row buffer, sized once: write_row never allocates
}

CsvLogWriter::~CsvLogWriter() = default;

void CsvLogWriter::write_row(const double* row) {
  // Formatted straight into the buffer by a format compiled at build time: no parsing of "{}", no
  // growth checks, no allocation.
  char* const begin = line_.data();
  char* p = begin;
  for (std::size_t i = 0; i < columns_; ++i) {
    p = write_field(p, row[i]);
    *p++ = ',';
  }
  if (columns_ == 0) {
    *p++ = '\n';
  } else {
    p[-1] = '\n';  // the last separator becomes the end of the line
  }
  const auto size = static_cast<std::size_t>(p - begin);
  if (std::fwrite(begin, 1, size, out_->stream()) != size) {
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
