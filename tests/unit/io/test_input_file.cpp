// read_input_file: only regular files, never more than the limit, each refusal with its reason
// (issue 13, classes 2 and 5). FIFOs and devices are made in a private folder.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <future>
#include <optional>
#include <string>

#include "temp_files.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/io/input_file.hpp"

namespace uavdyn {
namespace {

std::string error_of(const std::string& path, std::uintmax_t limit = kMaxInputFileBytes) {
  try {
    read_input_file(path, limit);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(InputFile, ReadsARegularFileWholeAndThroughALink) {
  const test::TempFiles files;
  std::string text(200000, 'x');
  text[100] = '\0';  // binary bytes are kept as they are
  const std::string path = files.write("a.yaml", text);
  EXPECT_EQ(read_input_file(path), text);
  const std::string link = files.dir() + "/link.yaml";
  std::filesystem::create_symlink(path, link);
  EXPECT_EQ(read_input_file(link), text);
  EXPECT_EQ(read_input_file(files.write("empty.yaml", "")), "");
}

TEST(InputFile, MissingFileIsNotFound) {
  const test::TempFiles files;
  EXPECT_EQ(error_of(files.dir() + "/none.yaml"), files.dir() + "/none.yaml: file not found");
  const std::string file = files.write("f.yaml", "x");
  EXPECT_NE(error_of(file + "/below.yaml").find("file not found"), std::string::npos);
  EXPECT_NE(error_of("").find("an empty file name"), std::string::npos);
}

TEST(InputFile, NonRegularFilesAreRefusedWithTheirKindNotNotFound) {
  const test::TempFiles files;
  EXPECT_EQ(error_of(files.dir()),
            files.dir() + ": is a directory, not a regular file: uavdyn reads its inputs only from regular files");
  EXPECT_NE(error_of("/dev/zero").find("/dev/zero: is a character device, not a regular file"), std::string::npos);
  EXPECT_NE(error_of("/dev/urandom").find("is a character device"), std::string::npos);
  EXPECT_EQ(describe_non_regular("/dev/zero"), "a character device");
  EXPECT_EQ(describe_non_regular(files.dir()), "a directory");
  EXPECT_EQ(describe_non_regular(files.dir() + "/none"), "");

  // A FIFO without a writer: refused at once (opening it for reading must not wait for a writer).
  const std::string fifo = files.dir() + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto refused = std::async(std::launch::async, [&] { return error_of(fifo); });
  ASSERT_EQ(refused.wait_for(std::chrono::seconds(20)), std::future_status::ready) << "read_input_file hung on a FIFO";
  EXPECT_EQ(refused.get(), fifo +
                               ": is a FIFO (named pipe), not a regular file: uavdyn reads its inputs only from "
                               "regular files");

  // A socket.
  const std::string sock = files.dir() + "/sock";
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  ASSERT_LT(sock.size(), sizeof addr.sun_path);
  sock.copy(addr.sun_path, sock.size());
  ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr), 0);
  EXPECT_NE(error_of(sock).find("is a socket, not a regular file"), std::string::npos);
  ::close(fd);
}

// check_input_file gives read_input_file's reasons without opening anything (a FIFO never blocks it).
TEST(InputFile, CheckWithoutOpeningGivesTheSameReasons) {
  const test::TempFiles files;
  const std::string good = files.write("good.yaml", "a: 1\n");
  EXPECT_EQ(check_input_file(good), std::nullopt);
  const std::string fifo = files.dir() + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& path : {fifo, files.dir(), std::string("/dev/zero"), files.dir() + "/none"}) {
    const std::optional<std::string> reason = check_input_file(path);
    ASSERT_TRUE(reason.has_value()) << path;
    EXPECT_EQ(path + ": " + *reason, error_of(path)) << "the two must word a refusal alike";
  }
  const std::string link = files.dir() + "/broken.yaml";
  std::filesystem::create_symlink(files.dir() + "/nowhere.yaml", link);
  EXPECT_EQ(check_input_file(link), "is a broken symbolic link (its target does not exist)");
  EXPECT_EQ(error_of(link), link + ": is a broken symbolic link (its target does not exist)");
  EXPECT_EQ(check_input_file(good, 2), "is 5 bytes: larger than the limit of 2 bytes for an input file, which keeps a "
                                       "wrong path from filling the memory (docs/limits.md)");
}

TEST(InputFile, ControlBytesOfAPathAreEscapedInTheMessage) {
  EXPECT_EQ(error_of("/tmp/\x1b[31mnone"), "/tmp/\\x1b[31mnone: file not found");
}

TEST(InputFile, LargerThanTheLimitIsRefusedWithTheLimit) {
  const test::TempFiles files;
  const std::string path = files.write("big.yaml", std::string(1001, 'a'));
  EXPECT_EQ(read_input_file(path, 1001).size(), 1001U);
  EXPECT_EQ(error_of(path, 1000), path +
                                      ": is 1001 bytes: larger than the limit of 1000 bytes for an input file, "
                                      "which keeps a wrong path from filling the memory (docs/limits.md)");
  EXPECT_EQ(kMaxInputFileBytes, std::uintmax_t{64} << 20);
}

TEST(InputFile, UnreadableFileSaysWhy) {
  if (::geteuid() == 0) {
    GTEST_SKIP() << "root reads files whatever their permissions";
  }
  const test::TempFiles files;
  const std::string path = files.write("secret.yaml", "a: 1\n");
  std::filesystem::permissions(path, std::filesystem::perms::none);
  EXPECT_EQ(error_of(path), path + ": cannot be read: Permission denied");
}

}  // namespace
}  // namespace uavdyn
