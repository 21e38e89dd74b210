#include "uavdyn/math/lookup_table.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cassert>
#include <cmath>

#include "uavdyn/core/error.hpp"
#include "uavdyn/core/limits.hpp"

namespace uavdyn {

void LookupTableParams::validate(const std::string& prefix) const {
  const std::size_t dims = breakpoints.size();
  if (dims < 1 || dims > static_cast<std::size_t>(LookupTable::kMaxDims)) {
    throw ConfigError(
        fmt::format("{}.breakpoints: {} dimensions: must have 1 to {}", prefix, dims, LookupTable::kMaxDims));
  }
  std::size_t count = 1;
  std::string shape;
  for (std::size_t d = 0; d < dims; ++d) {
    const std::vector<double>& x = breakpoints[d];
    if (x.size() < 2) {
      throw ConfigError(fmt::format("{}.breakpoints[{}]: {} breakpoints: must have at least 2", prefix, d, x.size()));
    }
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!std::isfinite(x[i])) {
        throw ConfigError(fmt::format("{}.breakpoints[{}][{}] = {}: must be finite", prefix, d, i, x[i]));
      }
      if (i > 0 && !(x[i] > x[i - 1])) {
        throw ConfigError(fmt::format(
            "{}.breakpoints[{}][{}] = {}: must be greater than breakpoints[{}][{}] = {} (strictly increasing)", prefix,
            d, i, x[i], d, i - 1, x[i - 1]));
      }
    }
    shape += (d == 0 ? "" : " x ") + std::to_string(x.size());
    // Checked before multiplying: the product of the counts may not wrap around (four axes of
    // 65,536 breakpoints multiply to 2^64, which would read as 0 values).
    if (x.size() > kMaxTableValues || count > kMaxTableValues / x.size()) {
      throw ConfigError(fmt::format("{}.breakpoints: a grid of {} points or more: more than the limit of {} values "
                                    "per table (uavdyn/core/limits.hpp; docs/limits.md)",
                                    prefix, shape, kMaxTableValues));
    }
    count *= x.size();
  }
  if (values.size() != count) {
    throw ConfigError(fmt::format("{}.values: {} values: must be {} = {} (one per grid point, last dimension fastest)",
                                  prefix, values.size(), shape, count));
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw ConfigError(fmt::format("{}.values[{}] = {}: must be finite", prefix, i, values[i]));
    }
  }
}

LookupTable::LookupTable(const LookupTableParams& params, const std::string& prefix) {
  params.validate(prefix);
  dims_ = static_cast<int>(params.breakpoints.size());
  for (std::size_t d = 0; d < params.breakpoints.size(); ++d) {
    size_[d] = static_cast<int>(params.breakpoints[d].size());
    offset_[d] = bp_.size();
    bp_.insert(bp_.end(), params.breakpoints[d].begin(), params.breakpoints[d].end());
  }
  std::size_t stride = 1;
  for (int d = dims_ - 1; d >= 0; --d) {
    stride_[static_cast<std::size_t>(d)] = stride;
    stride *= static_cast<std::size_t>(size_[static_cast<std::size_t>(d)]);
  }
  // Corner k of a cell: bit (dims - 1 - d) of k selects the upper neighbour in dimension d, so the
  // lowest bit is the last dimension.
  const auto dims = static_cast<std::size_t>(dims_);
  for (std::size_t k = 0; k < (std::size_t{1} << dims); ++k) {
    for (std::size_t d = 0; d < dims; ++d) {
      if ((k >> (dims - 1 - d)) & 1U) {
        corner_[k] += stride_[d];
      }
    }
  }
  values_ = params.values;
}

std::span<const double> LookupTable::breakpoints(int d) const {
  const auto k = static_cast<std::size_t>(d);
  return {bp_.data() + offset_[k], static_cast<std::size_t>(size_[k])};
}

LookupTable::Bracket LookupTable::calc_bracket(std::span<const double> b, double x) {
  const std::size_t n = b.size();
  if (std::isnan(x)) {
    return {0, x};
  }
  if (x <= b[0]) {  // clamped below: the first cell at t = 0
    return {0, 0.0};
  }
  if (x >= b[n - 1]) {  // clamped above: the last cell at t = 1
    return {n - 2, 1.0};
  }
  // b[0] < x < b[n-1]: b[i] <= x < b[i+1]
  const auto i = static_cast<std::size_t>(std::upper_bound(b.begin(), b.end(), x) - b.begin() - 1);
  return {i, (x - b[i]) / (b[i + 1] - b[i])};
}

double LookupTable::calc(std::span<const double> x) const {
  assert(x.size() >= static_cast<std::size_t>(dims_));
  std::array<Bracket, kMaxDims> brackets;
  for (int d = 0; d < dims_; ++d) {
    brackets[static_cast<std::size_t>(d)] = calc_bracket(d, x[static_cast<std::size_t>(d)]);
  }
  return calc_bracketed(std::span<const Bracket>(brackets.data(), static_cast<std::size_t>(dims_)));
}

double LookupTable::calc_bracketed(std::span<const Bracket> brackets) const {
  assert(brackets.size() >= static_cast<std::size_t>(dims_));
  const auto dims = static_cast<std::size_t>(dims_);
  std::size_t base = 0;  // index in values_ of the lower corner of the cell
  for (std::size_t d = 0; d < dims; ++d) {
    base += brackets[d].index * stride_[d];
  }
  // Gather the 2^dims corners (corner_ order: the lowest bit of k is the last dimension), then
  // reduce the last dimension first, pairwise, then the next.
  std::array<double, std::size_t{1} << kMaxDims> c;
  std::size_t corners = std::size_t{1} << dims;
  const double* v = values_.data() + base;
  for (std::size_t k = 0; k < corners; ++k) {
    c[k] = v[corner_[k]];
  }
  for (std::size_t d = dims; d-- > 0;) {
    corners /= 2;
    const double td = brackets[d].t;
    for (std::size_t k = 0; k < corners; ++k) {
      c[k] = (1.0 - td) * c[2 * k] + td * c[2 * k + 1];
    }
  }
  return c[0];
}

}  // namespace uavdyn
