// Record: order, unique names, the kinds of value; and the helpers that fill it.
#include "uavdyn/core/record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace uavdyn {
namespace {

TEST(Record, KeepsTheOrderOfAdd) {
  Record r;
  r.add("z_m", 1.0).add("a_m", 2.0).add("m_m", 3.0);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r.fields()[0].first, "z_m");
  EXPECT_EQ(r.fields()[1].first, "a_m");
  EXPECT_EQ(r.fields()[2].first, "m_m");
  EXPECT_EQ(r.at("a_m").get<double>(), 2.0);
}

TEST(Record, RefusesANameTwiceAndNamesAMissingOne) {
  Record r;
  r.add("h_m", 1.0);
  EXPECT_THROW(r.add("h_m", 2.0), std::logic_error);
  try {
    (void)r.at("altitude_m");
    FAIL() << "no throw";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("'altitude_m'"), std::string::npos);
  }
}

TEST(Record, HoldsEveryKindOfValue) {
  Record inner;
  inner.add("x", true);
  Record r;
  r.add("null", RecordNull{})
      .add("flag", false)
      .add("count", 3)
      .add("number", 0.5)
      .add("text", "trimmed")
      .add("numbers", std::vector<double>{1.0, 2.0})
      .add("names", std::vector<std::string>{"u_mps", "w_mps"})
      .add("matrix", RecordMatrix{{1.0, 2.0}, {3.0, 4.0}})
      .add("nested", inner)
      .add("list", std::vector<Record>{inner, inner});
  EXPECT_TRUE(r.at("null").holds<RecordNull>());
  EXPECT_TRUE(r.at("flag").holds<bool>());
  EXPECT_EQ(r.at("count").get<std::int64_t>(), 3);  // an int is an integer, not a bool or a number
  EXPECT_TRUE(r.at("text").holds<std::string>());    // a const char* is a string, not a bool
  EXPECT_EQ(r.at("matrix").get<RecordMatrix>()[1][0], 3.0);
  EXPECT_EQ(r.at("nested").get<Record>(), inner);
  EXPECT_EQ(r.at("list").get<std::vector<Record>>().size(), 2u);
}

TEST(Record, HelpersFillItExactly) {
  EXPECT_TRUE(finite_or_null(std::numeric_limits<double>::infinity()).holds<RecordNull>());
  EXPECT_TRUE(finite_or_null(std::nan("")).holds<RecordNull>());
  EXPECT_EQ(finite_or_null(-200.0).get<double>(), -200.0);
  Eigen::MatrixXd M(2, 3);
  M << 1, 2, 3, 4, 5, 6;
  const RecordMatrix rows = matrix_rows(M);
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_EQ(rows[0].size(), 3u);
  EXPECT_EQ(rows[1][2], 6.0);  // row-major
  EXPECT_TRUE(matrix_rows(Eigen::MatrixXd(0, 5)).empty());
  const Record n = named_numbers({"u_dot_mps2", "v_dot_mps2"}, {0.25, -0.5});
  EXPECT_EQ(n.fields()[1].first, "v_dot_mps2");
  EXPECT_EQ(n.at("u_dot_mps2").get<double>(), 0.25);
  EXPECT_THROW(named_numbers({"a"}, {1.0, 2.0}), std::logic_error);
}

}  // namespace
}  // namespace uavdyn
