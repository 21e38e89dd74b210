#include "uavdyn/vocabulary/reference_geometry.hpp"

#include "uavdyn/core/validate.hpp"

namespace uavdyn {

void ReferenceGeometry::validate(const std::string& prefix) const {
  require_positive(area, prefix + ".area_m2");
  require_positive(span, prefix + ".span_m");
  require_positive(chord, prefix + ".chord_m");
}

}  // namespace uavdyn
