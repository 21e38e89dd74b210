// The ziggurat's table and slow paths (uavdyn/core/normal_stream.hpp; docs/models.md,
// "Sensors").
#include "uavdyn/core/normal_stream.hpp"

#include <cmath>
#include <numbers>

namespace uavdyn {

namespace {

double gauss(double x) { return std::exp(-0.5 * x * x); }

ZigguratTable make_table() {
  ZigguratTable t;
  const double r = kZigguratR;
  // The common layer area: the base rectangle [0, r] x [0, f(r)] plus the tail's integral
  // int_r^inf exp(-x^2/2) dx = sqrt(pi/2) erfc(r / sqrt(2)).
  const double v = r * gauss(r) + std::sqrt(0.5 * std::numbers::pi) * std::erfc(r / std::numbers::sqrt2);
  t.x[0] = v / gauss(r);
  t.f[0] = 0.0;  // unused: the base layer has no wedge (beyond r it samples the tail)
  t.x[1] = r;
  t.f[1] = gauss(r);
  for (int k = 1; k < kZigguratLayers - 1; ++k) {
    const double f_next = t.f[k] + v / t.x[k];
    t.x[k + 1] = std::sqrt(-2.0 * std::log(f_next));
    t.f[k + 1] = f_next;
  }
  // The top layer closes at the peak: r makes f[255] + v / x[255] = 1 to double precision.
  t.x[kZigguratLayers] = 0.0;
  t.f[kZigguratLayers] = 1.0;
  return t;
}

}  // namespace

const ZigguratTable& ziggurat_table() {
  static const ZigguratTable table = make_table();
  return table;
}

double NormalStream::normal_slow(std::uint64_t w, double x) {
  const ZigguratTable& t = *table_;
  for (;;) {
    const auto layer = static_cast<unsigned>(w & 0xFFU);
    const bool negative = (w & 0x100U) != 0;
    if (x < t.x[layer + 1]) {
      return negative ? -x : x;
    }
    if (layer == 0) {
      // The tail x > r, exactly (Marsaglia 1964).
      for (;;) {
        const double xt = -std::log(uniform_open0()) / kZigguratR;
        const double y = -std::log(uniform_open0());
        if (2.0 * y > xt * xt) {
          return negative ? -(kZigguratR + xt) : kZigguratR + xt;
        }
      }
    }
    // The wedge of layer `layer` between x[layer + 1] and x[layer]: accept below the curve.
    const double u = static_cast<double>(next() >> 11) * 0x1.0p-53;
    if (t.f[layer] + u * (t.f[layer + 1] - t.f[layer]) < gauss(x)) {
      return negative ? -x : x;
    }
    w = next();
    x = static_cast<double>(w >> 11) * 0x1.0p-53 * t.x[w & 0xFFU];
  }
}

}  // namespace uavdyn
