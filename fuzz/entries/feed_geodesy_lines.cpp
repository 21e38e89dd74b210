// Entry function of the CLI's geodesy line filters (apps/uavdyn/line_reader.hpp), with the
// conversions of apps/uavdyn/cmd_geo.cpp (repeated here: they are local to that file).

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>

#include "fuzz_entries.hpp"
#include "line_reader.hpp"
#include "uavdyn/frames/geodetic.hpp"
#include "uavdyn/frames/ned.hpp"
#include "uavdyn/math/types.hpp"

namespace uavdyn::fuzz {

namespace {

using cli::Triple;

Geodetic to_geodetic(const Triple& deg) { return Geodetic{deg[0] * kRadPerDeg, deg[1] * kRadPerDeg, deg[2]}; }
Triple to_triple_deg(const Geodetic& geo) { return {geo.lat * kDegPerRad, geo.lon * kDegPerRad, geo.h}; }
Triple to_triple(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

std::optional<std::string> check_result(const Triple& geo_deg) {
  for (const double v : geo_deg) {
    if (!std::isfinite(v)) {
      return "the conversion gave NaN/inf";
    }
  }
  return cli::check_result_height(geo_deg[2]);
}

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
  static const cli::ColumnNames geo{"lat_deg", "lon_deg", "h_m"};
  static const cli::ColumnNames ecef{"x_m", "y_m", "z_m"};
  static const cli::ColumnNames ned_columns{"north_m", "east_m", "down_m"};
  static const LocalNed ned(Geodetic{45.0 * kRadPerDeg, 7.0 * kRadPerDeg, 100.0});
  const std::string text(input);
  std::string errors;
  int status = 0;
  status |= run_filter(
      text, geo,
      [](const Triple& in, Triple& out) -> std::optional<std::string> {
        if (auto reason = cli::check_geodetic_deg(in[0], in[1], in[2])) {
          return reason;
        }
        out = to_triple(calc_p_EoP_E(to_geodetic(in)));
        return std::nullopt;
      },
      errors);
  status |= run_filter(
      text, ecef,
      [](const Triple& in, Triple& out) -> std::optional<std::string> {
        out = to_triple_deg(calc_geodetic(Vec3(in[0], in[1], in[2])));
        return check_result(out);
      },
      errors);
  status |= run_filter(
      text, geo,
      [](const Triple& in, Triple& out) -> std::optional<std::string> {
        if (auto reason = cli::check_geodetic_deg(in[0], in[1], in[2])) {
          return reason;
        }
        out = to_triple(ned.calc_p_NoP_N(to_geodetic(in)));
        return std::nullopt;
      },
      errors);
  status |= run_filter(
      text, ned_columns,
      [](const Triple& in, Triple& out) -> std::optional<std::string> {
        out = to_triple_deg(ned.calc_geodetic(Vec3(in[0], in[1], in[2])));
        return check_result(out);
      },
      errors);
  return {status == 0, errors};
}

}  // namespace uavdyn::fuzz
