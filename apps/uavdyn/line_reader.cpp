#include "line_reader.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <istream>
#include <system_error>

namespace uavdyn::cli {

namespace {
constexpr std::string_view kBlanks = " \t\r\n\v\f";
constexpr std::size_t kMaxQuoted = 80;
// Bytes read per call of istream::getline: the line is assembled from such chunks.
constexpr std::size_t kChunkBytes = 4096;

bool height_in_range(double h_m) {
  return h_m >= kMinHeight_m - kHeightSlack_m && h_m <= kMaxHeight_m + kHeightSlack_m;
}
}  // namespace

LineRead read_line(std::istream& in, std::string& line, std::size_t max_line_bytes, std::size_t max_skip_bytes) {
  line.clear();
  char chunk[kChunkBytes];
  std::size_t total = 0;  // bytes of this line read so far, kept or not
  for (;;) {
    // getline stores up to kChunkBytes - 1 bytes; it sets failbit when the chunk fills before the
    // newline (or when nothing at all was read at the end of input), eofbit at the end of input.
    in.getline(chunk, static_cast<std::streamsize>(sizeof chunk));
    auto n = static_cast<std::size_t>(in.gcount());
    const bool at_end = in.eof() || in.bad();
    const bool chunk_full = !at_end && in.fail();
    if (!at_end && !chunk_full && n > 0) {
      --n;  // the newline, counted by gcount but not stored
    }
    if (line.size() < max_line_bytes) {
      line.append(chunk, std::min(n, max_line_bytes - line.size()));
    }
    total += n;
    if (chunk_full) {
      in.clear(in.rdstate() & ~std::ios::failbit);
      if (total > max_skip_bytes) {
        return LineRead::no_end;
      }
      continue;
    }
    if (at_end && total == 0 && n == 0) {
      return LineRead::end;
    }
    return total > max_line_bytes ? LineRead::too_long : LineRead::line;
  }
}

bool is_blank_or_comment(std::string_view line) {
  const std::size_t first = line.find_first_not_of(kBlanks);
  return first == std::string_view::npos || line[first] == '#';
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t pos = 0;
  while ((pos = line.find_first_not_of(kBlanks, pos)) != std::string_view::npos) {
    const std::size_t end = line.find_first_of(kBlanks, pos);
    const std::size_t len = (end == std::string_view::npos ? line.size() : end) - pos;
    fields.push_back(line.substr(pos, len));
    pos += len;
  }
  return fields;
}

std::string quote(std::string_view text) {
  std::string q = "'";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    const bool escape = u < 0x20 || u >= 0x7f || c == '\'' || c == '\\';
    if (q.size() - 1 + (escape ? 4 : 1) > kMaxQuoted) {
      return q + "'...";
    }
    if (escape) {
      q += fmt::format("\\x{:02x}", u);
    } else {
      q += c;
    }
  }
  return q + "'";
}

std::optional<std::string> parse_finite(std::string_view field, double& value) {
  std::string_view digits = field;
  if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-' && digits[1] != '+') {
    digits.remove_prefix(1);  // from_chars does not take a leading '+'
  }
  const char* const first = digits.data();
  const char* const last = first + digits.size();
  double parsed = 0.0;
  const auto [ptr, ec] = std::from_chars(first, last, parsed, std::chars_format::general);
  if (ec == std::errc::result_out_of_range && ptr == last) {
    return fmt::format("number out of the range of double {}", quote(field));
  }
  if (ec != std::errc() || ptr != last) {
    return fmt::format("not a number {}", quote(field));
  }
  if (!std::isfinite(parsed)) {
    return fmt::format("NaN/inf not allowed: {}", quote(field));
  }
  value = parsed;
  return std::nullopt;
}

std::optional<std::string> parse_triple(std::string_view line, const ColumnNames& names, Triple& values) {
  const std::vector<std::string_view> fields = split_fields(line);
  if (fields.size() < values.size()) {
    return fmt::format("too few fields (got {}, need {}: {} {} {})", fields.size(), values.size(), names[0], names[1],
                       names[2]);
  }
  if (fields.size() > values.size()) {
    return fmt::format("too many fields (got {}, need {}: {} {} {})", fields.size(), values.size(), names[0], names[1],
                       names[2]);
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (auto reason = parse_finite(fields[i], values[i])) {
      return fmt::format("{} in field {} ({})", *reason, i + 1, names[i]);
    }
  }
  return std::nullopt;
}

std::optional<std::string> check_geodetic_deg(double lat_deg, double lon_deg, double h_m) {
  if (!(std::isfinite(lat_deg) && std::isfinite(lon_deg) && std::isfinite(h_m))) {
    return "NaN/inf not allowed";
  }
  if (!(lat_deg >= kMinLat_deg && lat_deg <= kMaxLat_deg)) {
    return fmt::format("latitude {} out of [{}, {}] deg", lat_deg, kMinLat_deg, kMaxLat_deg);
  }
  if (!(lon_deg >= kMinLon_deg && lon_deg <= kMaxLon_deg)) {
    return fmt::format("longitude {} out of [{}, {}] deg", lon_deg, kMinLon_deg, kMaxLon_deg);
  }
  if (!height_in_range(h_m)) {
    return fmt::format("height {} out of [{}, {}] m", h_m, kMinHeight_m, kMaxHeight_m);
  }
  return std::nullopt;
}

std::optional<std::string> check_result_height(double h_m) {
  if (!height_in_range(h_m)) {
    return fmt::format("height of the result {} out of [{}, {}] m, where the conversion is accurate", h_m, kMinHeight_m,
                       kMaxHeight_m);
  }
  return std::nullopt;
}

int run_triple_filter(std::istream& in, std::FILE* out, std::FILE* err, const ColumnNames& names,
                      const Convert& convert) {
  // std::cin is tied to std::cout: untied, reading a line no longer flushes stdout (one write
  // system call per line otherwise). Nothing here prompts, so nothing needs the flush.
  in.tie(nullptr);
  int status = 0;
  std::string line;
  Triple values{};
  Triple result{};
  for (long line_no = 1;; ++line_no) {
    const LineRead read = read_line(in, line);
    if (read == LineRead::end) {
      break;
    }
    if (read == LineRead::no_end) {
      fmt::print(err,
                 "error: line {}: no end of line in the first {} bytes (starts {}): standard input "
                 "is not lines of text; stopped reading\n",
                 line_no, kMaxSkipBytes, quote(line));
      status = 1;
      break;
    }
    if (read == LineRead::too_long) {
      fmt::print(err, "error: line {}: line too long (more than {} bytes; starts {}): skipped\n", line_no,
                 kMaxLineBytes, quote(line));
      status = 1;
      continue;
    }
    if (is_blank_or_comment(line)) {
      continue;
    }
    std::optional<std::string> reason = parse_triple(line, names, values);
    if (!reason) {
      reason = convert(values, result);
    }
    if (reason) {
      fmt::print(err, "error: line {}: {}\n", line_no, *reason);
      status = 1;
      continue;
    }
    fmt::print(out, "{} {} {}\n", result[0], result[1], result[2]);
  }
  if (in.bad()) {
    fmt::print(err, "error: reading standard input failed\n");
    status = 1;
  }
  if (std::fflush(out) != 0 || std::ferror(out)) {
    fmt::print(err, "error: writing standard output failed\n");
    status = 1;
  }
  return status;
}

}  // namespace uavdyn::cli
