#include "uavdyn/io/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <utility>

namespace uavdyn {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& reason) {
  throw std::runtime_error(fmt::format("cannot write the output file '{}': {}", path, reason));
}

std::string errno_text(int err) { return std::strerror(err); }

/// The folder of `path` must exist and be a folder.
void check_folder(const std::string& path, const std::string& target) {
  fs::path folder = fs::path(target).parent_path();
  if (folder.empty()) {
    folder = ".";
  }
  struct stat st {};
  if (::stat(folder.c_str(), &st) != 0) {
    fail(path, fmt::format("its folder '{}' cannot be used: {}", folder.string(), errno_text(errno)));
  }
  if (!S_ISDIR(st.st_mode)) {
    fail(path, fmt::format("'{}' is not a folder", folder.string()));
  }
}

/// The file mode for a new file: 0666 less the process's umask (read without changing it for long).
mode_t new_file_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

}  // namespace

OutputFile::OutputFile(std::string path, const std::vector<std::string>& inputs, double fifo_reader_wait_s)
    : path_(std::move(path)) {
  if (path_.empty()) {
    fail(path_, "an empty file name");
  }
  target_ = path_;
  struct stat st {};
  bool exists = ::lstat(path_.c_str(), &st) == 0;
  if (exists && S_ISLNK(st.st_mode)) {
    // A link to a device or a pipe (/dev/stdout in a pipeline) is opened through the link; a link
    // to a regular file, or one that dangles, is resolved so that the file itself is replaced.
    exists = ::stat(path_.c_str(), &st) == 0;
    if (!exists || S_ISREG(st.st_mode)) {
      std::error_code ec;
      const fs::path resolved = fs::weakly_canonical(path_, ec);
      if (ec) {
        fail(path_, fmt::format("the symbolic link cannot be followed: {}", ec.message()));
      }
      target_ = resolved.string();
    }
  } else if (!exists && errno != ENOENT) {
    fail(path_, errno_text(errno));
  }
  if (exists && S_ISDIR(st.st_mode)) {
    fail(path_, "is a directory");
  }
  if (exists && (S_ISBLK(st.st_mode) || S_ISSOCK(st.st_mode))) {
    fail(path_, S_ISBLK(st.st_mode) ? "is a block device: a log is never written to one"
                                    : "is a socket: a log is never written to one");
  }
  for (const std::string& input : inputs) {
    struct stat in {};
    if (exists && ::stat(input.c_str(), &in) == 0 && in.st_dev == st.st_dev && in.st_ino == st.st_ino) {
      fail(path_, fmt::format("is the input file '{}' of this run: refusing to overwrite it", input));
    }
  }
  if (exists && (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))) {
    // Written directly: a rename over a device or a FIFO would replace it with a regular file.
    // O_NONBLOCK: a FIFO without a reader fails with ENXIO instead of blocking; the reader is
    // waited for, polling, at most fifo_reader_wait_s (it often starts just after the writer).
    direct_ = true;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(fifo_reader_wait_s);
    int fd = -1;
    while ((fd = ::open(target_.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC)) < 0 && errno == ENXIO &&
           std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (fd < 0) {
      const int err = errno;
      fail(path_, err == ENXIO ? fmt::format("is a FIFO (named pipe) that no program reads from (waited {} s)",
                                             fifo_reader_wait_s)
                               : errno_text(err));
    }
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    file_ = ::fdopen(fd, "w");
    if (file_ == nullptr) {
      ::close(fd);
      fail(path_, errno_text(errno));
    }
    return;
  }
  if (exists && !S_ISREG(st.st_mode)) {
    fail(path_, "is not a regular file");
  }
  check_folder(path_, target_);
  std::string name = target_ + ".XXXXXX.partial";
  const int fd = ::mkstemps(name.data(), 8);
  if (fd < 0) {
    fail(path_, fmt::format("cannot create a temporary file beside it: {}", errno_text(errno)));
  }
  ::fchmod(fd, exists ? (st.st_mode & 07777) : new_file_mode());
  temp_ = name;
  file_ = ::fdopen(fd, "w");
  if (file_ == nullptr) {
    const int err = errno;
    ::close(fd);
    ::unlink(temp_.c_str());
    fail(path_, errno_text(err));
  }
}

OutputFile::~OutputFile() {
  if (file_ != nullptr) {
    std::fclose(file_);
  }
  if (!temp_.empty()) {
    ::unlink(temp_.c_str());
  }
}

void OutputFile::commit() {
  const bool written = std::fflush(file_) == 0 && std::ferror(file_) == 0;
  const int write_errno = errno;
  const bool closed = std::fclose(file_) == 0;
  const int close_errno = errno;
  file_ = nullptr;
  if (!written || !closed) {
    const std::string reason = errno_text(written ? close_errno : write_errno);
    if (!temp_.empty()) {
      ::unlink(temp_.c_str());
      temp_.clear();
    }
    fail(path_, fmt::format("writing failed: {}", reason));
  }
  if (direct_) {
    return;
  }
  struct stat st {};
  if (::lstat(target_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    fail(path_, "it stopped being a regular file during the run: not replaced (the log is left in " + temp_ + ")");
  }
  if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp_.c_str());
    temp_.clear();
    fail(path_, fmt::format("cannot move the log into place: {}", errno_text(err)));
  }
  temp_.clear();
}

std::string OutputFile::keep_partial() noexcept {
  if (file_ != nullptr) {
    std::fclose(file_);
    file_ = nullptr;
  }
  if (direct_) {
    return path_;
  }
  std::string kept = std::exchange(temp_, std::string());
  const std::string partial = target_ + ".partial";
  struct stat st {};
  const bool free = ::lstat(partial.c_str(), &st) != 0 || S_ISREG(st.st_mode);
  if (free && ::rename(kept.c_str(), partial.c_str()) == 0) {
    kept = partial;
  }
  return kept;
}

}  // namespace uavdyn
