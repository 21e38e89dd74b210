#include "uavdyn/core/shared_library.hpp"

#include <dlfcn.h>

namespace uavdyn {

SharedLibrary::SharedLibrary(const char* soname, bool global) : soname_(soname) {
  handle_ = ::dlopen(soname, RTLD_NOW | (global ? RTLD_GLOBAL : RTLD_LOCAL));
  if (handle_ == nullptr) {
    const char* why = ::dlerror();
    error_ = why != nullptr ? why : soname_ + ": cannot be loaded";
  }
}

void* SharedLibrary::symbol(const char* name) {
  if (handle_ == nullptr) {
    return nullptr;
  }
  void* p = ::dlsym(handle_, name);
  if (p == nullptr && error_.empty()) {
    error_ = soname_ + ": no symbol " + name;
  }
  return p;
}

}  // namespace uavdyn
