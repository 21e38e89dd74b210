#pragma once
/// @file
/// The seeded white-noise source of the turbulence (one stream per run) and calc_run_seed.

#include <array>
#include <cstdint>

#include "uavdyn/core/normal_stream.hpp"

namespace uavdyn {

// ---- noise (turbulence_noise.cpp) --------------------------------------------------------------

/// Seed of run `run_index` of a set of runs with one base seed: the (run_index + 1)-th output of
/// SplitMix64 started at `base_seed` (Steele, Lea & Flood 2014; Vigna's splitmix64.c):
///   z = base_seed + (run_index + 1) * 0x9E3779B97F4A7C15 (mod 2^64),
///   z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9; z = (z ^ (z >> 27)) * 0x94D049BB133111EB;
///   return z ^ (z >> 31).
/// Distinct run indexes of one base give distinct, well-mixed seeds; the result depends on
/// nothing else, so a run reproduces whatever other runs exist.
std::uint64_t calc_run_seed(std::uint64_t base_seed, std::uint64_t run_index);

/// Salt that sets the turbulence's stream apart from the sensors' (sensors_detail::kSensorSeedSalt,
/// "sensors"): the ASCII bytes of "turbulnc".
inline constexpr std::uint64_t kTurbulenceSeedSalt = 0x74757262756c6e63ULL;

/// White-noise source of one run: a NormalStream (core/normal_stream.hpp: SplitMix64 words, the
/// 256-layer ziggurat) started at calc_run_seed(seed ^ kTurbulenceSeedSalt, 0). Owned by the caller
/// (one per run); not thread-safe, not shared. Reproducibility: the same seed gives the same
/// samples bit for bit on any platform with the same libm (integer arithmetic throughout; exp and
/// log only in the ziggurat's table and its 1.5 % of slow draws).
class TurbulenceNoise {
 public:
  /// A stream seeded with `seed`.
  explicit TurbulenceNoise(std::uint64_t seed);

  /// Six independent N(0, 1/h) samples: the unit-intensity white noise held over a step of length
  /// h (s), h > 0. Always six, whatever the model uses, so the stream layout is fixed.
  std::array<double, 6> draw(double h);

  /// The seed the stream was started with.
  std::uint64_t seed() const { return seed_; }

 private:
  std::uint64_t seed_;
  NormalStream stream_;
};

}  // namespace uavdyn
