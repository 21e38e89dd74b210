// The `gust` section: one discrete 1-cosine gust (a mapping) or several (a list of mappings), in
// body axes, each a function of the distance flown through the air since its start time.

#include "io/internal/sections.hpp"

namespace uavdyn::io_detail {

namespace {
constexpr const char* kBody = "u, v, w (body axes)";

DiscreteGustParams read_one_gust(const Value& value) {
  const MapReader r(value, {"start_time_s", "length_m", "amplitude_mps", "shape"});
  DiscreteGustParams p;
  if (const auto start = r.find("start_time_s")) {
    p.start_time = start->number();
    if (!(p.start_time >= 0.0)) {
      start->fail("must be >= 0 (the penetration distance starts at 0 at t = 0: a gust begins during the run)");
    }
  }
  const Value length = r.require("length_m");
  p.length_B = length.is_scalar() ? Vec3::Constant(length.number()) : length.vec3(kBody);
  p.amplitude_B = r.require("amplitude_mps").vec3(kBody);
  if (const auto shape = r.find("shape")) {
    p.shape = shape->choice<DiscreteGustShape>(
        {{"rise_and_hold", DiscreteGustShape::rise_and_hold}, {"full_cycle", DiscreteGustShape::full_cycle}});
  }
  r.validated([&](const std::string& prefix) { p.validate(prefix); });
  return p;
}
}  // namespace

std::vector<DiscreteGustParams> read_gusts(const Value& gust) {
  std::vector<DiscreteGustParams> gusts;
  if (gust.node().IsSequence()) {
    for (const Value& item : gust.items()) {
      gusts.push_back(read_one_gust(item));
    }
  } else {
    gusts.push_back(read_one_gust(gust));
  }
  return gusts;
}

}  // namespace uavdyn::io_detail
