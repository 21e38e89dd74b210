#include "standard_input.hpp"

#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <istream>

#include <fmt/core.h>

namespace uavdyn::cli {

std::optional<std::string> check_standard_input() {
  struct stat st {};
  if (::fstat(STDIN_FILENO, &st) != 0) {
    return std::string("standard input cannot be used: ") + std::strerror(errno);
  }
  if (S_ISDIR(st.st_mode)) {
    return "standard input is a directory, not a file or a stream of lines";
  }
  return std::nullopt;
}

FdInputBuffer::int_type FdInputBuffer::underflow() {
  if (gptr() < egptr()) {
    return traits_type::to_int_type(*gptr());
  }
  if (error_) {
    return traits_type::eof();
  }
  for (;;) {
    const ssize_t n = ::read(fd_, buffer_.data(), buffer_.size());
    if (n > 0) {
      setg(buffer_.data(), buffer_.data(), buffer_.data() + n);
      return traits_type::to_int_type(*gptr());
    }
    if (n == 0) {
      return traits_type::eof();
    }
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      // A descriptor left non-blocking by the caller: wait until it has data, as a blocking one.
      pollfd p{fd_, POLLIN, 0};
      ::poll(&p, 1, -1);
      continue;
    }
    if (errno != EINTR) {
      error_ = std::strerror(errno);
      return traits_type::eof();
    }
  }
}

int run_triple_filter_on_standard_input(const ColumnNames& names, const Convert& convert) {
  if (const auto reason = check_standard_input()) {
    fmt::print(stderr, "error: {}\n", *reason);
    return 1;
  }
  FdInputBuffer buffer(STDIN_FILENO);
  std::istream in(&buffer);
  int status = run_triple_filter(in, stdout, stderr, names, convert);
  if (buffer.error()) {
    fmt::print(stderr, "error: reading standard input failed: {}\n", *buffer.error());
    status = 1;
  }
  return status;
}

}  // namespace uavdyn::cli
