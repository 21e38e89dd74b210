// OutputFile and CsvLogWriter: nothing but a regular file is ever renamed over, special files are
// written directly, inputs are refused, temporaries are unique, and an interrupted log is kept as
// <path>.partial (issue 13, class 4). Device nodes and FIFOs are made in a private folder: the
// machine's /dev/null is never the target.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "temp_files.hpp"
#include "uavdyn/io/csv_log.hpp"
#include "uavdyn/io/output_file.hpp"

namespace uavdyn {
namespace {

namespace fs = std::filesystem;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The names of the files in `dir` that end in ".partial".
std::vector<std::string> partials(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".partial") {
      out.push_back(e.path().filename().string());
    }
  }
  return out;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(OutputFile, RegularFileAppearsOnlyAtCommitAndKeepsItsMode) {
  const test::TempFiles files;
  const std::string path = files.write("log.csv", "old\n");
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  {
    OutputFile out(path);
    std::fputs("new\n", out.stream());
    EXPECT_FALSE(out.is_direct());
    EXPECT_EQ(slurp(path), "old\n");  // untouched until commit
    EXPECT_EQ(partials(files.dir()).size(), 1U);
    out.commit();
  }
  EXPECT_EQ(slurp(path), "new\n");
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_TRUE(partials(files.dir()).empty());
}

TEST(OutputFile, WithoutCommitNothingIsLeft) {
  const test::TempFiles files;
  {
    OutputFile out(files.dir() + "/log.csv");
    std::fputs("rows\n", out.stream());
  }
  EXPECT_FALSE(fs::exists(files.dir() + "/log.csv"));
  EXPECT_TRUE(partials(files.dir()).empty());
}

TEST(OutputFile, TwoWritersOfOnePathHaveTheirOwnTemporaries) {
  const test::TempFiles files;
  const std::string path = files.dir() + "/log.csv";
  OutputFile a(path), b(path);
  std::fputs("from a\n", a.stream());
  std::fputs("from b\n", b.stream());
  EXPECT_EQ(partials(files.dir()).size(), 2U);
  a.commit();
  EXPECT_EQ(slurp(path), "from a\n");
  b.commit();
  EXPECT_EQ(slurp(path), "from b\n");  // each complete, the last one wins
  EXPECT_TRUE(partials(files.dir()).empty());
}

TEST(OutputFile, CharacterDeviceIsWrittenDirectlyAndStaysADevice) {
  const test::TempFiles files;
  const std::string node = files.dir() + "/null";
  if (::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) {
    GTEST_SKIP() << "mknod needs root (CI runs as root)";
  }
  {
    OutputFile out(node);
    EXPECT_TRUE(out.is_direct());
    std::fputs("discarded\n", out.stream());
    out.commit();
  }
  struct stat st {};
  ASSERT_EQ(::stat(node.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "the device node was replaced";
  EXPECT_TRUE(partials(files.dir()).empty());
}

TEST(OutputFile, FifoIsWrittenDirectlyAndWithoutAReaderFailsAfterItsWait) {
  const test::TempFiles files;
  const std::string fifo = files.dir() + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(error_of([&] { OutputFile out(fifo, {}, 0.05); }).find("is a FIFO (named pipe) that no program reads from"),
            std::string::npos);
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  {
    OutputFile out(fifo);
    EXPECT_TRUE(out.is_direct());
    std::fputs("through the pipe\n", out.stream());
    out.commit();
  }
  char buffer[64] = {};
  EXPECT_EQ(::read(reader, buffer, sizeof buffer - 1), 17);
  EXPECT_STREQ(buffer, "through the pipe\n");
  ::close(reader);
  struct stat st {};
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

TEST(OutputFile, DirectoryMissingFolderAndInputsAreRefusedWithTheReason) {
  const test::TempFiles files;
  EXPECT_NE(error_of([&] { OutputFile out(files.dir()); }).find("is a directory"), std::string::npos);
  const std::string missing = error_of([&] { OutputFile out(files.dir() + "/no/such/log.csv"); });
  EXPECT_NE(missing.find("cannot write the output file '" + files.dir() + "/no/such/log.csv'"), std::string::npos)
      << missing;
  EXPECT_NE(missing.find("No such file or directory"), std::string::npos) << missing;
  const std::string scenario = files.write("s.yaml", "scenario\n");
  const std::string link = files.dir() + "/link.yaml";
  fs::create_symlink(scenario, link);
  for (const std::string& target : {scenario, link}) {
    const std::string msg = error_of([&] { OutputFile out(target, {"other.yaml", scenario}); });
    EXPECT_NE(msg.find("is the input file '" + scenario + "' of this run: refusing to overwrite it"), std::string::npos)
        << msg;
  }
  EXPECT_EQ(slurp(scenario), "scenario\n");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_TRUE(partials(files.dir()).empty());
}

TEST(OutputFile, SymbolicLinkKeepsTheLinkAndReplacesItsTarget) {
  const test::TempFiles files;
  const std::string target = files.write("real.csv", "old\n");
  const std::string link = files.dir() + "/link.csv";
  fs::create_symlink("real.csv", link);
  OutputFile out(link);
  std::fputs("new\n", out.stream());
  out.commit();
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(slurp(target), "new\n");
}

TEST(OutputFile, FullDiskFailsTheCommitAndLeavesNothing) {
  // /dev/full accepts the open and fails every write with ENOSPC; it is a character device, so
  // it is written directly (nothing replaced), and the error must surface at commit.
  if (!fs::exists("/dev/full")) {
    GTEST_SKIP() << "no /dev/full";
  }
  OutputFile out("/dev/full");
  std::fputs(std::string(100000, 'x').c_str(), out.stream());
  const std::string msg = error_of([&] { out.commit(); });
  EXPECT_NE(msg.find("writing failed: No space left on device"), std::string::npos) << msg;
}

TEST(CsvLogWriter, InterruptedLogIsKeptAsPartialWithItsStatusLine) {
  const test::TempFiles files;
  const std::string path = files.dir() + "/log.csv";
  CsvLogWriter w(path, {"time_s", "h_m"});
  const double row[2] = {0.5, 100.0};
  w.write_row(row);
  EXPECT_EQ(w.keep_partial("interrupted", "interrupted at t = 0.5 s\nby SIGINT"), path + ".partial");
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(slurp(path + ".partial"),
            "time_s,h_m\n0.5,100\n# status: interrupted: interrupted at t = 0.5 s by SIGINT\n");
  EXPECT_EQ(partials(files.dir()), std::vector<std::string>{"log.csv.partial"});
}

TEST(CsvLogWriter, FinishedLogIsInPlaceWithItsStatusLine) {
  const test::TempFiles files;
  const std::string path = files.dir() + "/log.csv";
  {
    CsvLogWriter w(path, {"time_s"});
    const double row[1] = {1.0};
    w.write_row(row);
    w.finish("completed", "reached the end time t = 1 s");
  }
  EXPECT_EQ(slurp(path), "time_s\n1\n# status: completed: reached the end time t = 1 s\n");
  EXPECT_TRUE(partials(files.dir()).empty());
}

}  // namespace
}  // namespace uavdyn
