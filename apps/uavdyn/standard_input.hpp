#pragma once
// Standard input of the line filters, read from file descriptor 0 directly: a check of what it is
// before anything is read (a directory is refused), and a stream buffer that keeps the reason of a
// read error, which std::cin would turn into a silent end of input.
#include <array>
#include <optional>
#include <streambuf>
#include <string>

#include "line_reader.hpp"

namespace uavdyn::cli {

/// Checks file descriptor 0 before a filter reads it (fstat): the reason it cannot be read as
/// lines, e.g. "standard input is a directory, not a file or a stream of lines", or
/// "standard input cannot be used: Bad file descriptor" when it is closed; nothing otherwise.
/// Regular files, pipes, FIFOs, sockets, terminals and character devices (/dev/null, /dev/zero)
/// pass: a filter reads them line by line with bounded memory (line_reader.hpp).
std::optional<std::string> check_standard_input();

/// A read-only stream buffer over a file descriptor, with a buffer of its own (64 KiB). A read
/// error ends the input and is kept: error() gives its strerror text ("Is a directory").
class FdInputBuffer : public std::streambuf {
 public:
  /// Reads from `fd` (not owned: never closed here).
  explicit FdInputBuffer(int fd) : fd_(fd) {}

  /// The strerror text of the read error that ended the input, if one did.
  const std::optional<std::string>& error() const { return error_; }

 protected:
  int_type underflow() override;

 private:
  int fd_;
  std::optional<std::string> error_;
  std::array<char, 65536> buffer_{};
};

/// run_triple_filter on standard input (an FdInputBuffer over descriptor 0), to stdout and
/// stderr: checks standard input first (check_standard_input: "error: REASON", exit status 1
/// before anything is read), and reports a read error after the lines read before it.
/// @return the exit status: 0 when every line converted, 1 otherwise.
int run_triple_filter_on_standard_input(const ColumnNames& names, const Convert& convert);

}  // namespace uavdyn::cli
