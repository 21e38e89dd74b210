#include "uavdyn/sitl/json_reply.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>
#include <cmath>
#include <cstring>

namespace uavdyn {

namespace {

/// Appends text and numbers at p; the caller guarantees room for a whole reply (kSitlReplyMaxSize).
/// A number goes through a format compiled at build time (the CSV log's, io/csv_log.cpp): the
/// same shortest round-trip text as fmt::format("{}", v), without parsing "{}" at run time (the
/// bridge's largest cost per frame before, issue #19).
struct Out {
  char* p;
  template <std::size_t N>
  void text(const char (&s)[N]) {
    std::memcpy(p, s, N - 1);
    p += N - 1;
  }
  void num(double v) {
    if (!std::isfinite(v)) {
      text("null");
      return;
    }
    p = fmt::format_to(p, FMT_COMPILE("{}"), v);
  }
  void vec(const Vec3& v) {
    *p++ = '[';
    num(v.x());
    *p++ = ',';
    num(v.y());
    *p++ = ',';
    num(v.z());
    *p++ = ']';
  }
};

}  // namespace

std::size_t format_sitl_reply(const SitlReplyState& s, char* out, std::size_t capacity) {
  // 18 numbers of at most 24 characters ("-2.2250738585072014e-308") and 117 of text: 549 < 640.
  char local[kSitlReplyMaxSize];
  char* const begin = capacity >= kSitlReplyMaxSize ? out : local;
  Out o{begin};
  o.text("\n{\"timestamp\":");
  o.num(s.t);
  o.text(",\"imu\":{\"gyro\":");
  o.vec(s.gyro_B);
  o.text(",\"accel_body\":");
  o.vec(s.accel_B);
  o.text("},\"position\":");
  o.vec(s.p_NoBo_N);
  o.text(",\"velocity\":");
  o.vec(s.v_NB_N);
  o.text(",\"quaternion\":[");
  for (int i = 0; i < 4; ++i) {
    o.num(s.q_NB_wxyz[i]);
    *o.p++ = i < 3 ? ',' : ']';
  }
  o.text(",\"airspeed\":");
  o.num(s.airspeed);
  o.text("}\n");
  const auto n = static_cast<std::size_t>(o.p - begin);
  if (n > capacity) {
    return 0;
  }
  if (begin == local) {
    std::memcpy(out, local, n);
  }
  return n;
}

}  // namespace uavdyn
