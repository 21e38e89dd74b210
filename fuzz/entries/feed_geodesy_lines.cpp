// Entry function of the CLI's geodesy line filters (apps/uavdyn/line_reader.hpp) with the CLI's own
// conversions (apps/uavdyn/geo_conversions.hpp).

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "fuzz_entries.hpp"
#include "geo_conversions.hpp"
#include "line_reader.hpp"
#include "uavdyn/frames/geodetic.hpp"
#include "uavdyn/frames/ned.hpp"
#include "uavdyn/math/types.hpp"

namespace uavdyn::fuzz {

namespace {

/// A FILE that keeps what is written to it in memory, closed at the end of its scope.
class MemoryFile {
 public:
  MemoryFile() : file_(open_memstream(&data_, &size_)) {
    if (file_ == nullptr) {
      std::abort();
    }
  }
  ~MemoryFile() {
    std::fclose(file_);
    std::free(data_);
  }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;
  std::FILE* get() const { return file_; }
  std::string text() {
    std::fflush(file_);
    return std::string(data_, size_);
  }

 private:
  char* data_ = nullptr;
  std::size_t size_ = 0;
  std::FILE* file_;
};

/// Runs one filter over the input; appends its messages to `errors`; returns its exit status.
int run_filter(const std::string& input, const cli::ColumnNames& names, const cli::Convert& convert,
               std::string& errors) {
  std::istringstream in(input);
  MemoryFile out;
  MemoryFile err;
  const int status = cli::run_triple_filter(in, out.get(), err.get(), names, convert);
  const std::string messages = err.text();
  if ((status == 0) != messages.empty()) {
    std::abort();  // a failing filter says why; a clean one says nothing
  }
  errors += messages;
  return status;
}

}  // namespace

Outcome feed_geodesy_lines(std::string_view input) {
  static const LocalNed ned(Geodetic{45.0 * kRadPerDeg, 7.0 * kRadPerDeg, 100.0});
  const std::string text(input);
  std::string errors;
  int status = 0;
  status |= run_filter(text, cli::kGeoColumns, cli::make_geo2ecef(), errors);
  status |= run_filter(text, cli::kEcefColumns, cli::make_ecef2geo(), errors);
  status |= run_filter(text, cli::kGeoColumns, cli::make_geo2ned(ned), errors);
  status |= run_filter(text, cli::kNedColumns, cli::make_ned2geo(ned), errors);
  return {status == 0, errors};
}

}  // namespace uavdyn::fuzz
