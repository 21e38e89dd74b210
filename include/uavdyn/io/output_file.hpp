#pragma once
/// @file
/// An output file that never destroys anything and never looks complete before it is.
///
/// - A regular file (or a path that does not exist yet) is written under a unique temporary name in
///   its own folder, `<path>.<random>.partial`, and renamed over `<path>` only by commit(). Two runs
///   writing the same path never share a temporary file; a run killed with SIGKILL leaves only its
///   `.partial`. A symbolic link is followed: its target is replaced, the link kept.
/// - A character device (/dev/null, a terminal) or a FIFO is written directly, never through a
///   temporary and a rename: renaming over /dev/null as root would replace the machine's
///   /dev/null with a regular file. A FIFO is waited on for a reader for a bounded time (a reader
///   often starts just after the writer), then it is an error, never a hang.
/// - A directory, a block device or a socket is refused, as is a path that is one of the run's
///   inputs (the scenario, the airframe, a control table), compared by file identity.
/// Every error names the path and the reason (with the system's errno text where there is one).

#include <cstdio>
#include <string>
#include <vector>

namespace uavdyn {

class OutputFile {
 public:
  /// Opens `path` for writing by the rules above. Throws std::runtime_error naming the path and the
  /// reason. `inputs` are the files the run reads; `path` may not be any of them. A FIFO without a
  /// reader is waited on for at most `fifo_reader_wait_s` seconds.
  explicit OutputFile(std::string path, const std::vector<std::string>& inputs = {},
                      double fifo_reader_wait_s = kFifoReaderWait_s);

  /// How long a FIFO output waits for a reader by default (s).
  static constexpr double kFifoReaderWait_s = 10.0;
  /// Without commit() or keep_partial(): the temporary file is removed.
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// The stream to write to.
  std::FILE* stream() const { return file_; }

  /// Flushes and closes the file and renames the temporary over the path. Throws
  /// std::runtime_error when a write failed (a full disk: the temporary is then removed) or the
  /// rename failed.
  void commit();

  /// Closes the file and leaves it as `<path>.partial` (renamed from the unique temporary; a
  /// special file is just closed): for a run that was interrupted. Returns the name it left, or ""
  /// when the file could not be kept. Never throws.
  std::string keep_partial() noexcept;

  /// Whether the output is a special file written directly (a device or a FIFO).
  bool is_direct() const { return direct_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;    // as given
  std::string target_;  // the regular file to replace (the link's target for a symbolic link)
  std::string temp_;    // the unique temporary, "" for a direct output
  std::FILE* file_ = nullptr;
  bool direct_ = false;
};

}  // namespace uavdyn
