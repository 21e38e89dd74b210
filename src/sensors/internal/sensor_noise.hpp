#pragma once
// The sensors' white-noise source: one counter-based stream per sensor (docs/models.md, "Sensors").

#include <array>
#include <cstdint>

namespace uavdyn::sensors_detail {

/// Salt that sets the sensors' streams apart from the turbulence's, which is std::mt19937_64
/// seeded with the run's seed itself: the ASCII bytes of "sensors" (0x73656e736f7273).
inline constexpr std::uint64_t kSensorSeedSalt = 0x0073656e736f7273ULL;

/// Seed of sensor `index`'s stream from the suite's seed: calc_run_seed(seed ^ kSensorSeedSalt,
/// index), the (index + 1)-th SplitMix64 output from that state (env/turbulence_noise.hpp).
std::uint64_t calc_sensor_stream_seed(std::uint64_t seed, std::uint64_t index);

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
/// is mix(seed + k * 0x9E3779B97F4A7C15); normals by the 256-layer ziggurat (Marsaglia & Tsang
/// 2000). One word gives the layer (its low 8 bits), the sign (bit 8) and a uniform u in [0, 1)
/// (the top 53 bits); x = u x[layer] is accepted at once when x < x[layer + 1] (98.5 % of the draws:
/// one word, no transcendental function). Otherwise the base layer samples the tail
/// x > r exactly (Marsaglia 1964: x = -ln(u1) / r, y = -ln(u2) until 2 y > x^2, r + x), the others
/// test the wedge against exp(-x^2 / 2) with one more word, and a rejected point starts over with
/// a new word. The number of words per draw so depends on the words themselves, which the seed
/// fixes: integer arithmetic is exact everywhere and the result is bit-identical across runs with
/// the same libm (the table and the slow paths use exp and log).
class SensorNoise {
 public:
  explicit SensorNoise(std::uint64_t seed = 0) : state_(seed), table_(&ziggurat_table()) {}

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

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
  const ZigguratTable* table_;
};

}  // namespace uavdyn::sensors_detail
