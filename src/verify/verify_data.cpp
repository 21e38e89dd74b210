// Where the verify data is found (the rule is documented in uavdyn/verify/verify_data.hpp).

#include "uavdyn/verify/verify_data.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "uavdyn/core/error.hpp"

// Set by the build (cmake/uavdyn_install.cmake) for this file only; empty when not set (the
// wheel's build: its data comes through UAVDYN_DATA_DIR alone).
#ifndef UAVDYN_INSTALL_DATA_DIR
#define UAVDYN_INSTALL_DATA_DIR ""
#endif
#ifndef UAVDYN_SOURCE_ROOT_DIR
#define UAVDYN_SOURCE_ROOT_DIR ""
#endif

namespace uavdyn {

namespace {

namespace fs = std::filesystem;

bool is_folder(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

std::string join(const std::string& dir, const std::string& name) {
  return (fs::path(dir) / name).lexically_normal().string();
}

}  // namespace

std::string VerifyData::reference(const std::string& name) const { return join(reference_dir, name); }

std::string VerifyData::nesc(const std::string& name) const { return join(nesc_dir, name); }

VerifyData installed_verify_data(const std::string& data_dir) {
  return {join(data_dir, "verify/nesc"), join(data_dir, "verify/reference"), "installed"};
}

VerifyData source_tree_verify_data(const std::string& source_dir) {
  return {join(source_dir, "examples/nesc"), join(source_dir, "tests/data"), "source tree"};
}

VerifyData find_verify_data() {
  std::vector<std::string> looked;
  auto usable = [&looked](const VerifyData& d) {
    const bool ok = is_folder(d.nesc_dir) && is_folder(d.reference_dir);
    looked.push_back(fmt::format("{} and {} ({}{})", d.nesc_dir, d.reference_dir, d.origin, ok ? "" : ": missing"));
    return ok;
  };
  if (const char* env = std::getenv("UAVDYN_DATA_DIR"); env != nullptr && *env != '\0') {
    VerifyData d = installed_verify_data(env);
    d.origin = "UAVDYN_DATA_DIR";
    if (usable(d)) {
      return d;
    }
  }
  if (*UAVDYN_INSTALL_DATA_DIR != '\0') {
    if (const VerifyData d = installed_verify_data(UAVDYN_INSTALL_DATA_DIR); usable(d)) {
      return d;
    }
  }
  if (*UAVDYN_SOURCE_ROOT_DIR != '\0') {
    if (const VerifyData d = source_tree_verify_data(UAVDYN_SOURCE_ROOT_DIR); usable(d)) {
      return d;
    }
  }
  throw ConfigError(fmt::format("no verify data found (looked in {}); set UAVDYN_DATA_DIR to the folder that holds "
                                "verify/nesc and verify/reference (<prefix>/share/uavdyn)",
                                looked.empty() ? std::string("no data dir") : fmt::format("{}", fmt::join(looked, "; "))));
}

}  // namespace uavdyn
