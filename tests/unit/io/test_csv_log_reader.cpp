// Tests of uavdyn/io/csv_log_reader.hpp: a log written by CsvLogWriter (uavdyn/io/csv_log.hpp)
// reads back bit for bit (an independent round trip through text: fmt writes, std::from_chars
// reads), the writer's non-finite spellings, and each ConfigError with its line.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "uavdyn/core/error.hpp"
#include "uavdyn/core/limits.hpp"
#include "uavdyn/io/csv_log.hpp"
#include "uavdyn/io/csv_log_reader.hpp"

namespace uavdyn {
namespace {

namespace fs = std::filesystem;

/// A folder of its own for one test, removed at the end.
class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / ("uavdyn_csv_log_reader_" + std::to_string(::getpid()))) {
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

/// The message of parse_csv_log's ConfigError, or "(no error)".
std::string error_of(const std::string& text) {
  try {
    parse_csv_log(text, "log.csv");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(CsvLogReader, WriterLogReadsBackBitForBit) {
  TempDir dir;
  const std::string path = (dir.path() / "log.csv").string();
  const std::vector<std::string> columns{"time_s", "a", "b", "c", "d"};
  std::mt19937_64 bits(2026);
  std::vector<double> written;
  {
    CsvLogWriter writer(path, columns);
    for (int row = 0; row < 300; ++row) {
      double values[5] = {0.01 * row, 0, 0, 0, 0};
      for (int k = 1; k < 5; ++k) {
        do {  // any finite double: every exponent, subnormals, both zeros
          const std::uint64_t b = bits();
          std::memcpy(&values[k], &b, sizeof b);
        } while (!std::isfinite(values[k]));
      }
      if (row == 7) {
        values[1] = std::numeric_limits<double>::infinity();
        values[2] = -std::numeric_limits<double>::infinity();
        values[3] = -0.0;
        values[4] = std::numeric_limits<double>::denorm_min();
      }
      writer.write_row(values);
      written.insert(written.end(), values, values + 5);
    }
    writer.finish("completed", "reached the end time t = 3 s");
  }
  const CsvLog log = read_csv_log(path);
  EXPECT_EQ(log.column_names, columns);
  ASSERT_EQ(log.rows, 300u);
  ASSERT_EQ(log.values.size(), written.size());
  for (std::size_t i = 0; i < written.size(); ++i) {
    ASSERT_TRUE(same_bits(log.values[i], written[i])) << "value " << i << ": " << written[i];
  }
  EXPECT_EQ(log.reason, "completed");
  EXPECT_EQ(log.message, "reached the end time t = 3 s");
}

TEST(CsvLogReader, NaNAsTheWriterWritesIt) {
  TempDir dir;
  const std::string path = (dir.path() / "nan.csv").string();
  {
    CsvLogWriter writer(path, {"time_s", "h_m"});
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double row1[2] = {0.0, nan};
    const double row2[2] = {1.0, -nan};
    writer.write_row(row1);
    writer.write_row(row2);
    writer.finish("nonfinite", "");
  }
  const CsvLog log = read_csv_log(path);
  ASSERT_EQ(log.rows, 2u);
  EXPECT_TRUE(std::isnan(log.values[1]) && !std::signbit(log.values[1]));
  EXPECT_TRUE(std::isnan(log.values[3]) && std::signbit(log.values[3]));
  EXPECT_EQ(log.reason, "nonfinite");
  EXPECT_EQ(log.message, "");
}

TEST(CsvLogReader, NoRowsAndCrLf) {
  const CsvLog empty = parse_csv_log("time_s,h_m\n# status: completed: none\n", "x");
  EXPECT_EQ(empty.rows, 0u);
  EXPECT_TRUE(empty.values.empty());
  const CsvLog crlf = parse_csv_log("time_s\r\n2.5\r\n# status: ground: reached the ground\r\n", "x");
  ASSERT_EQ(crlf.rows, 1u);
  EXPECT_EQ(crlf.values[0], 2.5);
  EXPECT_EQ(crlf.message, "reached the ground");
  // The status line's newline may be missing (the writer always writes it).
  EXPECT_EQ(parse_csv_log("t\n1\n# status: completed: ok", "x").message, "ok");
}

TEST(CsvLogReader, Errors) {
  EXPECT_EQ(error_of(""), "log.csv:1: no header line naming the columns (expected e.g. 'time_s,lat_deg,...')");
  EXPECT_EQ(error_of("# status: completed: ok\n"),
            "log.csv:1: no header line naming the columns (expected e.g. 'time_s,lat_deg,...')");
  EXPECT_EQ(error_of("time_s,\n# status: completed: ok\n"),
            "log.csv:1: column 2 of the header is empty: every column needs a name");
  EXPECT_EQ(error_of("a,b,a\n# status: completed: ok\n"),
            "log.csv:1: column 3 'a' has the name of column 1: column names must be unique");
  EXPECT_EQ(error_of("a,b\n1,2,3\n# status: completed: ok\n"), "log.csv:2: 3 values, the header names 2 columns");
  EXPECT_EQ(error_of("a,b\n1,2\n1\n# status: completed: ok\n"), "log.csv:3: 1 values, the header names 2 columns");
  const std::string rule =
      ": not a number (expected a number as the log writer writes it: '.' decimal point, no blanks; nan, -nan, "
      "inf, -inf)";
  for (const std::string field : {"NaN", "infinity", "1e999", "+1", " 1", "1.5x", "", "0x10", "1\\x01"}) {
    SCOPED_TRACE(field);
    const std::string message = error_of("a,b\n0," + field + "\n# status: completed: ok\n");
    EXPECT_EQ(message.rfind("log.csv:2: column 2 (b) = '", 0), 0u) << message;
    EXPECT_NE(message.find(rule), std::string::npos) << message;
  }
  EXPECT_EQ(error_of(std::string("a\n\x01\n# status: completed: ok\n")), "log.csv:2: column 1 (a) = '\\x01'" + rule);
  EXPECT_EQ(error_of("a,b\n1,2\n"),
            "log.csv:3: no '# status: REASON: MESSAGE' line at the end: not a complete uavdyn sim log (was the run "
            "interrupted?)");
  EXPECT_EQ(error_of("a\n1\n\n# status: completed: ok\n"), "log.csv:3: a blank line among the rows");
  EXPECT_EQ(error_of("a\n# a note\n# status: completed: ok\n"),
            "log.csv:2: '# a note': a comment among the rows: only the last line, '# status: REASON: MESSAGE', "
            "may be a comment");
  EXPECT_EQ(error_of("a\n# status: completed\n"),
            "log.csv:2: '# status: completed': expected '# status: REASON: MESSAGE'");
  EXPECT_EQ(error_of("a\n# status: : no reason\n"),
            "log.csv:2: '# status: : no reason': expected '# status: REASON: MESSAGE'");
  EXPECT_EQ(error_of("a\n# status: completed: ok\n1\n"),
            "log.csv:3: a line after the status line: '# status: REASON: MESSAGE' must be the last line");
  EXPECT_EQ(error_of("a\n# status: completed: ok\n\n"),
            "log.csv:3: a line after the status line: '# status: REASON: MESSAGE' must be the last line");
}

TEST(CsvLogReader, ReadsOnlyRegularFiles) {
  TempDir dir;
  const auto error_reading = [](const std::string& path) -> std::string {
    try {
      read_csv_log(path);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "(no error)";
  };
  const std::string missing = (dir.path() / "missing.csv").string();
  EXPECT_EQ(error_reading(missing), missing + ": file not found");
  EXPECT_NE(error_reading(dir.path().string()).find("is a directory"), std::string::npos);
  EXPECT_NE(error_reading("/dev/null").find("is a character device, not a regular file"), std::string::npos);

  // A log may be larger than the other inputs (kMaxInputFileBytes, 64 MiB), up to kMaxCsvLogBytes.
  // Sparse files: their size is what the limit checks, and they take no disk.
  const std::string over = (dir.path() / "over.csv").string();
  fs::resize_file((std::ofstream(over), over), kMaxCsvLogBytes + 1);
  EXPECT_NE(error_reading(over).find("larger than the limit of 1073741824 bytes"), std::string::npos)
      << error_reading(over);
  const std::string big = (dir.path() / "big.csv").string();
  fs::resize_file((std::ofstream(big), big), kMaxInputFileBytes + 1);
  const std::string big_error = error_reading(big);  // read, then refused by the parser (zero bytes)
  EXPECT_EQ(big_error.find("larger than the limit"), std::string::npos) << big_error;
  EXPECT_NE(big_error.find("not a complete uavdyn sim log"), std::string::npos) << big_error;
}

}  // namespace
}  // namespace uavdyn
