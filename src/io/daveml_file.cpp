#include "uavdyn/io/daveml_file.hpp"

#include <filesystem>

#include "io/internal/daveml_file_key.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/daveml/parse.hpp"
#include "uavdyn/io/input_file.hpp"

namespace uavdyn {

DavemlModel load_daveml(const std::string& path) {
  const std::string text = read_input_file(path);
  daveml::Document doc = daveml::parse_document(text, path);
  daveml::Program program = daveml::Program::compile(doc);
  return {std::move(doc), std::move(program)};
}

namespace io_detail {

std::shared_ptr<const DavemlModel> read_daveml_file(const Value& file, std::string* path) {
  namespace fs = std::filesystem;
  const std::string name = file.string();
  if (name.empty()) {
    file.fail("must name a DAVE-ML file");
  }
  const fs::path resolved =
      fs::path(name).is_absolute() ? fs::path(name) : (fs::path(file.file()).parent_path() / name).lexically_normal();
  try {
    auto model = std::make_shared<const DavemlModel>(load_daveml(resolved.string()));
    if (path != nullptr) {
      *path = resolved.string();
    }
    return model;
  } catch (const ConfigError& e) {
    file.fail(e.what());
  }
}

}  // namespace io_detail

}  // namespace uavdyn
