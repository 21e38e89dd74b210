// Tests of uavdyn/io/csv_log.hpp, the CSV log writer: the values that are hard to print (0.1,
// 1/3, 1e-300, subnormals, -0.0, the largest double, the limits of the fixed form) read back bit
// for bit through std::from_chars (the reader of csv_log_reader.hpp), each written as its shortest
// round-trip text (the reference texts are the shortest decimal strings that round to the value,
// as Python's repr and Steele-White/Ryu define them), and write_row allocates nothing.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "uavdyn/io/csv_log.hpp"
#include "uavdyn/io/csv_log_reader.hpp"

namespace uavdyn {
namespace {

namespace fs = std::filesystem;

/// A file name of its own for one test, removed at the end.
class TempFile {
 public:
  explicit TempFile(const std::string& name)
      : path_(fs::temp_directory_path() / ("uavdyn_csv_log_" + std::to_string(::getpid()) + "_" + name)) {}
  ~TempFile() {
    std::error_code ec;
    fs::remove(path_, ec);
  }
  std::string path() const { return path_.string(); }

 private:
  fs::path path_;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

double from_bits(std::uint64_t b) {
  double d = 0.0;
  std::memcpy(&d, &b, sizeof d);
  return d;
}

/// A value and the shortest decimal text that rounds to it (its reference spelling).
struct Case {
  double value;
  const char* text;
};

const std::vector<Case>& hard_cases() {
  using L = std::numeric_limits<double>;
  static const std::vector<Case> cases = {
      {0.1, "0.1"},
      {1.0 / 3.0, "0.3333333333333333"},
      {2.0 / 3.0, "0.6666666666666666"},
      {1e-300, "1e-300"},
      {L::denorm_min(), "5e-324"},
      {from_bits(0x000fffffffffffffULL), "2.225073858507201e-308"},  // the largest subnormal
      {L::min(), "2.2250738585072014e-308"},                          // the smallest normal
      {-0.0, "-0"},
      {0.0, "0"},
      {L::max(), "1.7976931348623157e+308"},
      {L::lowest(), "-1.7976931348623157e+308"},
      {1.0 + L::epsilon(), "1.0000000000000002"},
      {9007199254740993.0, "9007199254740992"},  // 2^53 + 1 rounds to 2^53 at compile time
      {0.30000000000000004, "0.30000000000000004"},
      {123.456, "123.456"},
      {-25.000000000000004, "-25.000000000000004"},
      {1e15, "1000000000000000"},
      {1e16, "1e+16"},
      {1e-4, "0.0001"},
      {1e-5, "1e-05"},
      {5e-324 * 3.0, "1.5e-323"},
      // Whole numbers, written the integer way below 2^31 (PWM, frame counts, zeros), the float
      // way from 2^31 on: the same digits either side of the boundary.
      {1500.0, "1500"},
      {-1.0, "-1"},
      {65535.0, "65535"},
      {2147483647.0, "2147483647"},
      {-2147483647.0, "-2147483647"},
      {-2147483648.0, "-2147483648"},
      {2147483648.0, "2147483648"},
      {2147483647.5, "2147483647.5"},
      {1499.9999999999998, "1499.9999999999998"},
      {L::infinity(), "inf"},
      {-L::infinity(), "-inf"},
  };
  return cases;
}

TEST(CsvLogWriter, HardValuesReadBackBitForBitInTheirShortestText) {
  const std::vector<Case>& cases = hard_cases();
  std::vector<std::string> names;
  std::vector<double> row;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    names.push_back("c" + std::to_string(i));
    row.push_back(cases[i].value);
  }
  TempFile file("hard.csv");
  {
    CsvLogWriter writer(file.path(), names);
    writer.write_row(row.data());
    writer.write_row(row.data());
    writer.finish("completed", "done");
  }
  const std::string text = read_text(file.path());
  const std::size_t header_end = text.find('\n');
  const std::size_t row_end = text.find('\n', header_end + 1);
  ASSERT_NE(row_end, std::string::npos);
  std::string expected;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    expected += (i ? "," : "") + std::string(cases[i].text);
  }
  EXPECT_EQ(text.substr(header_end + 1, row_end - header_end - 1), expected);

  const CsvLog log = read_csv_log(file.path());
  ASSERT_EQ(log.rows, 2u);
  for (std::size_t r = 0; r < 2; ++r) {
    for (std::size_t i = 0; i < cases.size(); ++i) {
      EXPECT_TRUE(same_bits(log.values[r * cases.size() + i], cases[i].value)) << "column " << i << ": " << cases[i].text;
    }
  }
}

TEST(CsvLogWriter, EveryDoubleOfARandomSampleReadsBackBitForBit) {
  // 20,000 bit patterns (every exponent, both signs, subnormals), one 100-column row each 100.
  constexpr std::size_t kColumns = 100;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < kColumns; ++i) {
    names.push_back("c" + std::to_string(i));
  }
  std::uint64_t s = 0x9E3779B97F4A7C15ULL;  // splitmix64
  const auto next = [&s] {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  };
  std::vector<double> written;
  TempFile file("random.csv");
  {
    CsvLogWriter writer(file.path(), names);
    std::vector<double> row(kColumns);
    for (int r = 0; r < 200; ++r) {
      for (double& v : row) {
        do {
          v = from_bits(next());
        } while (!std::isfinite(v));
      }
      writer.write_row(row.data());
      written.insert(written.end(), row.begin(), row.end());
    }
    writer.finish("completed", "done");
  }
  const CsvLog log = read_csv_log(file.path());
  ASSERT_EQ(log.values.size(), written.size());
  for (std::size_t i = 0; i < written.size(); ++i) {
    ASSERT_TRUE(same_bits(log.values[i], written[i])) << "value " << i << ": " << written[i];
  }
}

TEST(CsvLogWriter, ARowWithoutColumnsIsAnEmptyLine) {
  TempFile file("empty.csv");
  {
    CsvLogWriter writer(file.path(), {});
    writer.write_row(nullptr);
    writer.finish("completed", "done");
  }
  EXPECT_EQ(read_text(file.path()), "\n\n# status: completed: done\n");
}

TEST(CsvLogWriter, WritingARowDoesNotAllocate) {
  const std::vector<Case>& cases = hard_cases();
  std::vector<std::string> names;
  std::vector<double> row;
  for (std::size_t i = 0; i < 60; ++i) {  // the widest texts, 60 columns
    names.push_back("c" + std::to_string(i));
    row.push_back(i % 2 ? std::numeric_limits<double>::lowest() : -cases[i % cases.size()].value);
  }
  CsvLogWriter writer("/dev/null", names);
  test::start_counting_allocations();
  for (int r = 0; r < 100; ++r) {
    writer.write_row(row.data());
  }
  EXPECT_EQ(test::stop_counting_allocations(), 0);
}

}  // namespace
}  // namespace uavdyn
