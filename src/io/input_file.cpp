#include "uavdyn/io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>
#include <cerrno>
#include <cstring>

#include "uavdyn/core/error.hpp"
#include "uavdyn/core/printable.hpp"

namespace uavdyn {

namespace {

std::string kind_of(mode_t mode) {
  if (S_ISREG(mode)) {
    return "";
  }
  if (S_ISDIR(mode)) {
    return "a directory";
  }
  if (S_ISCHR(mode)) {
    return "a character device";
  }
  if (S_ISBLK(mode)) {
    return "a block device";
  }
  if (S_ISFIFO(mode)) {
    return "a FIFO (named pipe)";
  }
  if (S_ISSOCK(mode)) {
    return "a socket";
  }
  return "not a regular file";
}

// The reasons, worded once for read_input_file and check_input_file.

std::string not_regular(const std::string& kind) {
  return fmt::format("is {}, not a regular file: uavdyn reads its inputs only from regular files", kind);
}

std::string too_large(std::uintmax_t size, std::uintmax_t max_bytes) {
  return fmt::format(
      "is {} bytes: larger than the limit of {} bytes for an input file, which keeps a wrong path "
      "from filling the memory (docs/limits.md)",
      size, max_bytes);
}

/// Why a path that stat or open failed on with `err` cannot be read.
std::string not_readable(const std::string& path, int err) {
  struct stat link {};
  if (err == ENOENT && ::lstat(path.c_str(), &link) == 0) {
    return "is a broken symbolic link (its target does not exist)";
  }
  if (err == ENOENT) {
    return "file not found";
  }
  if (err == ENOTDIR) {
    return "file not found (a part of the path is not a directory)";
  }
  return fmt::format("cannot be read: {}", std::strerror(err));
}

[[noreturn]] void fail(const std::string& path, const std::string& reason) {
  throw ConfigError(fmt::format("{}: {}", printable(path, 256), reason));
}

/// Closes a descriptor at the end of its scope.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) {
      ::close(fd);
    }
  }
};

}  // namespace

std::string describe_non_regular(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    return "";
  }
  return kind_of(st.st_mode);
}

std::optional<std::string> check_input_file(const std::string& path, std::uintmax_t max_bytes) {
  if (path.empty()) {
    return std::string("an empty file name");
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    return not_readable(path, errno);
  }
  if (const std::string kind = kind_of(st.st_mode); !kind.empty()) {
    return not_regular(kind);
  }
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    return too_large(static_cast<std::uintmax_t>(st.st_size), max_bytes);
  }
  if (::access(path.c_str(), R_OK) != 0) {
    return not_readable(path, errno);
  }
  return std::nullopt;
}

std::string read_input_file(const std::string& path, std::uintmax_t max_bytes) {
  if (path.empty()) {
    fail("''", "an empty file name");
  }
  // O_NONBLOCK: opening a FIFO without a writer would otherwise wait for one forever.
  const Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (f.fd < 0) {
    const int err = errno;
    if (const std::string kind = describe_non_regular(path); !kind.empty()) {
      fail(path, not_regular(kind));  // a socket cannot be opened at all
    }
    fail(path, not_readable(path, err));
  }
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) {
    fail(path, not_readable(path, errno));
  }
  if (const std::string kind = kind_of(st.st_mode); !kind.empty()) {
    fail(path, not_regular(kind));
  }
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    fail(path, too_large(static_cast<std::uintmax_t>(st.st_size), max_bytes));
  }
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(f.fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      fail(path, not_readable(path, errno));
    }
    if (n == 0) {
      break;
    }
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) {
      fail(path, too_large(text.size() + static_cast<std::size_t>(n), max_bytes));  // it grew while read
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace uavdyn
