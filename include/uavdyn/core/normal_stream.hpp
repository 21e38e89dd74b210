#pragma once
/// @file
/// N(0, 1) draws from a SplitMix64 counter stream by the 256-layer ziggurat: the white noise of the
/// turbulence (env/turbulence_noise.hpp) and of the sensors (docs/models.md, "Turbulence" and
/// "Sensors").

#include <array>
#include <cstdint>

#include "uavdyn/core/splitmix.hpp"

namespace uavdyn {

/// Layers of the normal ziggurat.
inline constexpr int kZigguratLayers = 256;
/// Right edge r of the ziggurat's base layer for 256 layers of f(x) = exp(-x^2 / 2) (Marsaglia &
/// Tsang 2000, "The Ziggurat Method for Generating Random Variables", J. Stat. Softw. 5(8)); the
/// common layer area v = r f(r) + the tail's area follows from it.
inline constexpr double kZigguratR = 3.6541528853610088;

/// The ziggurat's layer edges: layer k (0 the base) spans x in [0, x[k]] and f in [f[k], f[k+1]],
/// each of area v. x[0] = v / f(r) is the base layer's width as if its tail were a rectangle, f[0]
/// = 0; x[1] = r; x[k+1] = f^-1(f(x[k]) + v / x[k]); f[k] = f(x[k]) for k >= 1; x[256] = 0,
/// f[256] = 1 (the peak).
struct ZigguratTable {
  std::array<double, kZigguratLayers + 1> x{};
  std::array<double, kZigguratLayers + 1> f{};
};

/// The table, computed once on first use (thread-safe static initialization).
const ZigguratTable& ziggurat_table();

/// N(0, 1) draws from a SplitMix64 counter stream (Steele, Lea & Flood 2014): the k-th 64-bit word
/// (k = 1, 2, ...) is splitmix64's mix of seed + k * 0x9E3779B97F4A7C15; normals by the 256-layer
/// ziggurat (Marsaglia & Tsang 2000). One word gives the layer (its low 8 bits), the sign (bit 8)
/// and a uniform u in [0, 1) (the top 53 bits); x = u x[layer] is accepted at once when
/// x < x[layer + 1] (98.5 % of the draws: one word, no transcendental function). Otherwise the
/// base layer samples the tail x > r exactly (Marsaglia 1964: x = -ln(u1) / r, y = -ln(u2) until
/// 2 y > x^2, r + x), the others test the wedge against exp(-x^2 / 2) with one more word, and a
/// rejected point starts over with a new word. The number of words per draw so depends on the
/// words themselves, which the seed fixes: integer arithmetic is exact everywhere and the result
/// is bit-identical across runs and platforms with the same libm (the table and the slow paths use
/// exp and log). Its state is one word: copying or restarting a stream costs nothing.
class NormalStream {
 public:
  explicit NormalStream(std::uint64_t seed = 0) : state_(seed), table_(&ziggurat_table()) {}

  /// Always inlined: a call costs a third of the draw's fast path.
  [[gnu::always_inline]] double normal() {
    const std::uint64_t w = next();
    const auto layer = static_cast<unsigned>(w & 0xFFU);
    const double x = static_cast<double>(w >> 11) * 0x1.0p-53 * table_->x[layer];
    if (x < table_->x[layer + 1]) {
      return (w & 0x100U) != 0 ? -x : x;
    }
    return normal_slow(w, x);
  }

 private:
  /// The tail, the wedges and the restarts, for the first word w and its x = u x[layer].
  double normal_slow(std::uint64_t w, double x);
  /// A uniform in (0, 1] from the top 53 bits of a word.
  double uniform_open0() { return (static_cast<double>(next() >> 11) + 1.0) * 0x1.0p-53; }

  /// The next word: splitmix64 of the state, which then advances by its increment.
  std::uint64_t next() {
    const std::uint64_t w = splitmix64(state_);
    state_ += kSplitMixGamma;
    return w;
  }
  std::uint64_t state_;
  const ZigguratTable* table_;
};

}  // namespace uavdyn
