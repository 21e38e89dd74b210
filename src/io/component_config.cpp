// ComponentConfig's message for a wrong-type or empty access.

#include "uavdyn/io/component_config.hpp"

#include <cstdlib>
#include <memory>
#include <string>
#include <typeinfo>

#if defined(__GNUG__)
#include <cxxabi.h>
#endif

namespace uavdyn {

namespace {

/// The readable name of a type where the compiler offers one ("uavdyn::ConstantAeroParams").
std::string type_name(const std::type_info& t) {
#if defined(__GNUG__)
  int status = 0;
  const std::unique_ptr<char, void (*)(void*)> name(abi::__cxa_demangle(t.name(), nullptr, nullptr, &status),
                                                    std::free);
  if (status == 0 && name) {
    return name.get();
  }
#endif
  return t.name();
}

}  // namespace

std::string ComponentConfig::wrong_type_message(const std::type_info& asked) const {
  if (!holder_) {
    return asked == typeid(void) ? std::string("ComponentConfig: empty (no model)")
                                 : "ComponentConfig: empty (no model), asked for " + type_name(asked);
  }
  return "ComponentConfig: the " + section_ + " model '" + model_ + "' holds " + type_name(holder_->type()) + ", not " +
         type_name(asked);
}

}  // namespace uavdyn
