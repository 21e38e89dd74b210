// The `wind` section: a steady wind and an optional shear with height (linear, power law or
// logarithmic).

#include <string_view>

#include "io/internal/sections.hpp"

namespace uavdyn::io_detail {

namespace {
constexpr const char* kNed = "north, east, down";

/// The keys of `shear` besides `model`, with the models each applies to.
struct ShearKey {
  std::string_view key;
  bool linear, power_law, logarithmic;
  std::string_view applies;  ///< for the message when it does not apply
};
constexpr ShearKey kShearKeys[] = {
    {"gradient_ned_mps_per_m", true, false, false, "applies only to model linear"},
    {"reference_h_m", true, true, true, "applies only to models linear, power_law and logarithmic"},
    {"exponent", false, true, false, "applies only to model power_law"},
    {"roughness_length_m", false, false, true, "applies only to model logarithmic"},
    {"terrain_h_m", false, true, true, "applies only to models power_law and logarithmic"},
};

bool applies(const ShearKey& k, WindShearKind kind) {
  return (kind == WindShearKind::linear && k.linear) || (kind == WindShearKind::power_law && k.power_law) ||
         (kind == WindShearKind::logarithmic && k.logarithmic);
}

void read_shear(const Value& value, WindParams& p) {
  const MapReader shear(
      value, {"model", "gradient_ned_mps_per_m", "reference_h_m", "exponent", "roughness_length_m", "terrain_h_m"});
  p.shear = shear.require("model").choice<WindShearKind>({{"none", WindShearKind::none},
                                                          {"linear", WindShearKind::linear},
                                                          {"power_law", WindShearKind::power_law},
                                                          {"logarithmic", WindShearKind::logarithmic}});
  for (const ShearKey& k : kShearKeys) {
    if (!applies(k, p.shear)) {
      shear.forbid(k.key, k.applies);
    }
  }
  switch (p.shear) {
    case WindShearKind::none:
      break;
    case WindShearKind::linear:
      p.gradient_N = shear.require("gradient_ned_mps_per_m").vec3(kNed);
      p.reference_height = shear.number_or("reference_h_m", 0.0);
      break;
    case WindShearKind::power_law:
    case WindShearKind::logarithmic:
      // No default reference height: the profile is meaningless without the height of steady_ned_mps.
      p.reference_height = shear.number("reference_h_m");
      p.terrain_height = shear.number_or("terrain_h_m", 0.0);
      if (p.shear == WindShearKind::power_law) {
        p.exponent = shear.number("exponent");
      } else {
        p.roughness_length = shear.number("roughness_length_m");
      }
      break;
  }
}
}  // namespace

WindParams read_wind(const Value& wind) {
  const MapReader r(wind, {"steady_ned_mps", "shear"});
  WindParams p;
  p.steady_N = r.vec3_or("steady_ned_mps", Vec3::Zero(), kNed);
  if (const auto shear_value = r.find("shear")) {
    read_shear(*shear_value, p);
  }
  r.validated([&](const std::string& prefix) { p.validate(prefix); });
  return p;
}

}  // namespace uavdyn::io_detail
