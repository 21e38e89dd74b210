// Tests of the digests' readers (uavdyn/verify/nesc.hpp read_nesc_samples, the table checks of
// uavdyn/verify/table_checks.hpp) and of where the data is found (uavdyn/verify/verify_data.hpp):
// every bad file is named with its line, and each table check fails on a perturbed value.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "config_error.hpp"
#include "temp_files.hpp"
#include "uavdyn/verify/nesc.hpp"
#include "uavdyn/verify/table_checks.hpp"
#include "uavdyn/verify/verify_data.hpp"

namespace uavdyn {
namespace {

namespace fs = std::filesystem;

const VerifyData kSource = source_tree_verify_data(UAVDYN_SOURCE_DIR);

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Sets (or unsets) UAVDYN_DATA_DIR for the scope, then restores it.
class ScopedDataDir {
 public:
  explicit ScopedDataDir(const std::optional<std::string>& v) {
    if (const char* old = std::getenv("UAVDYN_DATA_DIR")) {
      old_ = old;
    }
    v ? ::setenv("UAVDYN_DATA_DIR", v->c_str(), 1) : ::unsetenv("UAVDYN_DATA_DIR");
  }
  ~ScopedDataDir() { old_ ? ::setenv("UAVDYN_DATA_DIR", old_->c_str(), 1) : ::unsetenv("UAVDYN_DATA_DIR"); }
  ScopedDataDir(const ScopedDataDir&) = delete;
  ScopedDataDir& operator=(const ScopedDataDir&) = delete;

 private:
  std::optional<std::string> old_;
};

/// A copy of the reference tables in the installed layout (<dir>/verify/reference), with the text
/// `from` in `file` replaced by `to` (once; the test fails when `from` is not there).
VerifyData perturbed_copy(const test::TempFiles& tmp, const std::string& file, const std::string& from,
                          const std::string& to) {
  const VerifyData d = installed_verify_data(tmp.dir());
  for (const char* f : {"us_standard_atmosphere_1976.csv", "geodesy_wgs84_geographiclib.csv",
                        "beard_mclain_mavsim_chap4.csv"}) {
    std::string text = read(kSource.reference(f));
    if (file == f) {
      const std::size_t at = text.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) {
        text.replace(at, from.size(), to);
      }
    }
    tmp.write(std::string("verify/reference/") + f, text);
  }
  return d;
}

// ---- NESC digests ----------------------------------------------------------------------------

const std::string kHeader = "time_s,variable,n_sims,mean,min,max,spread,sim_01,sim_02\n";

TEST(NescSamples, ReadsTheShippedDigest) {
  const std::vector<NescSample> s = read_nesc_samples(kSource.reference("nesc/Atmos_01_samples.csv"));
  ASSERT_EQ(s.size(), 210u);
  // First row: 0,gePosition_ft_X,4,20955646.3254198,...,20955646.3253,,20955646.32546,,...
  EXPECT_EQ(s[0].variable, "gePosition_ft_X");
  EXPECT_EQ(s[0].time, 0.0);
  EXPECT_EQ(s[0].line, 2u);
  EXPECT_EQ(s[0].sims.size(), 4u);
  EXPECT_DOUBLE_EQ(s[0].mean, 20955646.3254198);
}

TEST(NescSamples, BadFilesNameTheLine) {
  test::TempFiles tmp;
  auto msg = [&](const std::string& text) {
    const std::string p = tmp.write("s.csv", text);
    return test::config_error_of([&] { read_nesc_samples(p); });
  };
  const std::string p = tmp.dir() + "/s.csv";
  EXPECT_EQ(msg(kHeader + "5,h_ft,2,1,0.5,1.5,1,0.5,1.5\n5,h_ft,2,1,0.5,1.5,1,0.5,zz\n"),
            p + ":3: sim_02 = 'zz': not a finite number");
  EXPECT_EQ(msg(kHeader + "5,h_ft,2,1,0.5,1.5,1,0.5\n"), p + ":2: 8 fields, the header has 9");
  EXPECT_EQ(msg(kHeader + "5,h_ft,3,1,0.5,1.5,1,0.5,1.5\n"), p + ":2: n_sims = 3, but 2 tools' values are given");
  EXPECT_EQ(msg(kHeader + "-5,h_ft,2,1,0.5,1.5,1,0.5,1.5\n"), p + ":2: time_s = -5: must be >= 0");
  EXPECT_EQ(msg(kHeader + "nan,h_ft,2,1,0.5,1.5,1,0.5,1.5\n"), p + ":2: time_s = 'nan': not a finite number");
  EXPECT_EQ(msg(kHeader + "1e999,h_ft,2,1,0.5,1.5,1,0.5,1.5\n"), p + ":2: time_s = '1e999': not a finite number");
  EXPECT_EQ(msg(kHeader + ",h_ft,2,1,0.5,1.5,1,0.5,1.5\n"), p + ":2: time_s is empty: a number is required");
  EXPECT_EQ(msg(kHeader + "5,,2,1,0.5,1.5,1,0.5,1.5\n"), p + ":2: variable is empty");
  EXPECT_EQ(msg("time_s,variable\n"), p + ":1: header 'time_s,variable': must start with "
                                          "time_s,variable,n_sims,mean,min,max,spread,sim_01");
  EXPECT_EQ(msg(""), p + ": empty (no header line)");
  EXPECT_EQ(msg(std::string("\x7f" "ELF\x01\x02", 6) + "\n"), p + ":1: header '\x7f" "ELF\x01\x02': must start with "
                                                                  "time_s,variable,n_sims,mean,min,max,spread,sim_01");
  EXPECT_EQ(test::config_error_of([&] { read_nesc_samples(tmp.dir() + "/none.csv"); }),
            tmp.dir() + "/none.csv: cannot be read (file not found)");
  EXPECT_EQ(test::config_error_of([&] { read_nesc_samples(tmp.dir()); }),
            tmp.dir() + ": cannot be read (not a regular file)");
  // A tool without a value (an empty cell, a trailing one too) is left out; a CRLF line end is fine.
  const std::string ok = tmp.write("ok.csv", kHeader + "5,h_ft,1,1,1,1,0,,1\r\n6,h_ft,1,1,1,1,0,1,\n");
  const std::vector<NescSample> s = read_nesc_samples(ok);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].sims, std::vector<double>{1.0});
  EXPECT_EQ(s[1].sims, std::vector<double>{1.0});
}

TEST(NescSamples, ACaseWithACorruptDigestReportsIt) {
  // compare_nesc_case does not throw: the file and line are the check's error.
  test::TempFiles tmp;
  const std::string digest = tmp.write("verify/reference/nesc/Atmos_01_samples.csv", kHeader + "0,h_ft,x,,,,,,\n");
  VerifyData d = installed_verify_data(tmp.dir());
  d.nesc_dir = kSource.nesc_dir;
  const NescComparison r = compare_nesc_case(nesc_cases().front(), d);
  EXPECT_FALSE(r.check.passed());
  EXPECT_EQ(r.check.error, digest + ":2: n_sims = 'x': not a finite number");
  EXPECT_EQ(r.check.id, "nesc.Atmos_01");
}

// ---- The table checks: pass on the shipped tables, fail on a perturbed value ---------------------

TEST(TableChecks, PassOnTheShippedTables) {
  for (const CheckResult& r :
       {check_us1976_atmosphere(kSource), check_wgs84_geodesy(kSource), check_beard_mclain_chap4(kSource)}) {
    EXPECT_TRUE(r.passed()) << r.id << ": " << r.error << " worst " << r.quantity << " " << r.worst;
    EXPECT_LE(r.worst, r.tolerance) << r.id;
    EXPECT_GT(r.compared, 30u) << r.id;
  }
}

TEST(TableChecks, AtmosphereFailsOnAValueTwoDigitsOff) {
  // The 20 km row's temperature 216.6 K printed 216.8: 1.5 units of the last digit (0.1 K) from
  // the standard's 216.65 K (tolerance 1 unit).
  test::TempFiles tmp;
  const VerifyData d = perturbed_copy(tmp, "us_standard_atmosphere_1976.csv", ",216.6,5.529E+3", ",216.8,5.529E+3");
  const CheckResult r = check_us1976_atmosphere(d);
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.failed, 1u);
  EXPECT_EQ(r.quantity, "T_K at 20 km (units of the last digit, 0.1)");
  EXPECT_NEAR(r.worst, 1.5, 1e-9);
}

TEST(TableChecks, GeodesyFailsOnAMillimetre) {
  test::TempFiles tmp;
  const VerifyData d =
      perturbed_copy(tmp, "geodesy_wgs84_geographiclib.csv", "0.000000,0.000000,0.000,6378137.000000000",
                     "0.000000,0.000000,0.000,6378137.001000000");
  const CheckResult r = check_wgs84_geodesy(d);
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.failed, 2u);  // the position, and the height computed back from it
  EXPECT_NEAR(r.worst, 1e-3, 1e-9);
  EXPECT_EQ(r.quantity, "ECEF position (m) of (0.000000, 0.000000, 0.000 m)");
}

TEST(TableChecks, BeardMcLainFailsOnTheNinthDigit) {
  // Case 1's fx -12.109717001006562 N moved by 1e-9 N (10 times its tolerance).
  test::TempFiles tmp;
  const VerifyData d =
      perturbed_copy(tmp, "beard_mclain_mavsim_chap4.csv", "case1,fx,-12.109717001006562", "case1,fx,-12.109717002006562");
  const CheckResult r = check_beard_mclain_chap4(d);
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.failed, 1u);
  EXPECT_EQ(r.quantity, "fx of case1");
  EXPECT_NEAR(r.worst, 1e-9, 1e-11);
}

TEST(TableChecks, BadTablesAreErrorsWithTheLine) {
  test::TempFiles tmp;
  const VerifyData d = perturbed_copy(tmp, "beard_mclain_mavsim_chap4.csv", "case1,pd,-100", "case1,pd,-100\ncase1,pd,5");
  const CheckResult r = check_beard_mclain_chap4(d);
  EXPECT_FALSE(r.passed());
  EXPECT_NE(r.error.find("beard_mclain_mavsim_chap4.csv:9: pd of case case1 given twice"), std::string::npos) << r.error;
  test::TempFiles tmp2;
  const VerifyData d2 = perturbed_copy(tmp2, "beard_mclain_mavsim_chap4.csv", "wind,Va,", "wind,Vb,");
  EXPECT_NE(check_beard_mclain_chap4(d2).error.find("case 'wind' has no value 'Va'"), std::string::npos);
  test::TempFiles tmp3;
  const VerifyData d3 = perturbed_copy(tmp3, "geodesy_wgs84_geographiclib.csv", "lat_deg,", "latitude_deg,");
  EXPECT_NE(check_wgs84_geodesy(d3).error.find("geodesy_wgs84_geographiclib.csv:1: no column 'lat_deg'"),
            std::string::npos);
  test::TempFiles tmp4;
  const VerifyData d4 = perturbed_copy(tmp4, "geodesy_wgs84_geographiclib.csv", "\n90.000000,", "\n95.000000,");
  EXPECT_NE(check_wgs84_geodesy(d4).error.find(":4: lat_deg = 95, lon_deg = 0: out of range"), std::string::npos)
      << check_wgs84_geodesy(d4).error;
  test::TempFiles tmp5;
  const VerifyData d5 = perturbed_copy(tmp5, "us_standard_atmosphere_1976.csv", "\n0,", "\n90,");
  EXPECT_NE(check_us1976_atmosphere(d5).error.find(": z_geometric_km = 90: must be in [-5, 86]"), std::string::npos)
      << check_us1976_atmosphere(d5).error;
}

// ---- Where the data is found -------------------------------------------------------------------

TEST(VerifyData, DataDirFirstThenTheNextPlace) {
  test::TempFiles tmp;
  tmp.write("verify/nesc/x.yaml", "");
  tmp.write("verify/reference/x.csv", "");
  {
    const ScopedDataDir env(tmp.dir());
    const VerifyData d = find_verify_data();
    EXPECT_EQ(d.origin, "UAVDYN_DATA_DIR");
    EXPECT_EQ(d.nesc_dir, tmp.dir() + "/verify/nesc");
    EXPECT_EQ(d.reference_dir, tmp.dir() + "/verify/reference");
    EXPECT_EQ(d.reference("nesc/Atmos_01_samples.csv"), tmp.dir() + "/verify/reference/nesc/Atmos_01_samples.csv");
  }
  {
    // A data dir without verify/ (or with half of it): the next place, as for the airframes; this
    // test program's library is built with the installed and the source-tree places.
    fs::remove_all(tmp.dir() + "/verify/reference");
    const ScopedDataDir env(tmp.dir());
    const VerifyData d = find_verify_data();
    EXPECT_NE(d.origin, "UAVDYN_DATA_DIR");
    EXPECT_TRUE(fs::is_directory(d.nesc_dir)) << d.nesc_dir;
  }
  const ScopedDataDir none(std::nullopt);
  EXPECT_NO_THROW(find_verify_data());
}

TEST(VerifyData, Layouts) {
  EXPECT_EQ(source_tree_verify_data("/src").nesc_dir, "/src/examples/nesc");
  EXPECT_EQ(source_tree_verify_data("/src").reference_dir, "/src/tests/data");
  EXPECT_EQ(installed_verify_data("/usr/share/uavdyn/").nesc_dir, "/usr/share/uavdyn/verify/nesc");
  EXPECT_EQ(installed_verify_data("/usr/share/uavdyn").reference_dir, "/usr/share/uavdyn/verify/reference");
  EXPECT_EQ(installed_verify_data("/usr/share/uavdyn").nesc("vehicles/sphere.yaml"),
            "/usr/share/uavdyn/verify/nesc/vehicles/sphere.yaml");
}

}  // namespace
}  // namespace uavdyn
