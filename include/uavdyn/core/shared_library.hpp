#pragma once
/// @file
/// A system library opened with dlopen, by its soname, when it is first needed (issue #22,
/// start-up): a process that never reads a DAVE-ML file, writes a trajectory file or runs under
/// an MPI launcher neither maps nor relocates libxml2, HDF5 or MPI and what they pull in.

#include <string>

namespace uavdyn {

/// An opened library and the symbols taken from it. Never unloaded: a process opens it once.
class SharedLibrary {
 public:
  /// Opens `soname` (e.g. "libxml2.so.2"). `global` makes its symbols visible to the libraries it
  /// loads itself later (MPI's components). Never throws: a failure is kept in error().
  explicit SharedLibrary(const char* soname, bool global = false);
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;
  ~SharedLibrary() = default;

  /// Points `to` (a function pointer, or a pointer to a global variable) at the symbol `name`; a
  /// missing symbol makes the library unusable and error() names it.
  template <class Pointer>
  void bind(Pointer& to, const char* name) {
    to = reinterpret_cast<Pointer>(symbol(name));
  }

  /// Whether the library was opened and every bound symbol was found.
  bool usable() const { return error_.empty(); }
  /// Why it is not usable: the loader's message or the missing symbol; empty when usable.
  const std::string& error() const { return error_; }

 private:
  void* symbol(const char* name);

  void* handle_ = nullptr;
  std::string soname_;
  std::string error_;
};

}  // namespace uavdyn
