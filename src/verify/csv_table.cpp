// The verify checks' CSV digests (src/verify/internal/csv_table.hpp).

#include "verify/internal/csv_table.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "uavdyn/core/error.hpp"
#include "uavdyn/core/printable.hpp"

namespace uavdyn::verify_detail {

namespace {

constexpr std::uintmax_t kMaxDigestBytes = 16u << 20;  // the largest digest is 30 KiB

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) {
    cells.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') {
    cells.emplace_back();  // a trailing empty cell
  }
  return cells;
}

}  // namespace

CsvTable read_csv_table(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw ConfigError(fmt::format("{}: cannot be read ({})", path,
                                  fs::exists(path, ec) ? "not a regular file" : "file not found"));
  }
  if (fs::file_size(path, ec) > kMaxDigestBytes) {
    throw ConfigError(fmt::format("{}: larger than {} bytes: not a reference digest", path, kMaxDigestBytes));
  }
  std::ifstream in(path);
  if (!in) {
    throw ConfigError(fmt::format("{}: cannot be read", path));
  }
  CsvTable t;
  t.file = path;
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    if (line.empty() || line[0] == '#') {
      continue;
    }
    std::vector<std::string> cells = split(line);
    if (t.header.empty()) {
      t.header = std::move(cells);
      continue;
    }
    if (cells.size() != t.header.size()) {
      throw ConfigError(fmt::format("{}:{}: {} fields, the header has {}", path, n, cells.size(), t.header.size()));
    }
    t.rows.push_back({n, std::move(cells)});
  }
  if (t.header.empty()) {
    throw ConfigError(fmt::format("{}: empty (no header line)", path));
  }
  return t;
}

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) {
      return i;
    }
  }
  throw ConfigError(fmt::format("{}:1: no column '{}' (columns: {})", file, name, fmt::join(header, ", ")));
}

const std::string& CsvTable::text(const Row& row, std::size_t col) const {
  if (col >= row.cells.size()) {
    throw ConfigError(fmt::format("{}:{}: {} missing", file, row.line, col < header.size() ? header[col] : "a field"));
  }
  return row.cells[col];
}

bool CsvTable::optional_number(const Row& row, std::size_t col, double& out) const {
  const std::string& s = text(row, col);
  if (s.empty()) {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(x) || errno == ERANGE) {
    throw ConfigError(fmt::format("{}:{}: {} = '{}': not a finite number", file, row.line, header[col], printable(s)));
  }
  out = x;
  return true;
}

double CsvTable::number(const Row& row, std::size_t col) const {
  double x = 0.0;
  if (!optional_number(row, col, x)) {
    throw ConfigError(fmt::format("{}:{}: {} is empty: a number is required", file, row.line, header[col]));
  }
  return x;
}

}  // namespace uavdyn::verify_detail
