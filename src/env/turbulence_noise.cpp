// The white-noise source of the continuous turbulence and the per-run seed derivation.
// Normalisation and reproducibility: uavdyn/env/turbulence.hpp, docs/models.md "Turbulence".
#include <cmath>

#include "uavdyn/core/splitmix.hpp"
#include "uavdyn/env/turbulence.hpp"

namespace uavdyn {

std::uint64_t calc_run_seed(std::uint64_t base_seed, std::uint64_t run_index) {
  // Output number run_index + 1 of the SplitMix64 generator whose state starts at base_seed.
  return splitmix64(base_seed + run_index * kSplitMixGamma);
}

TurbulenceNoise::TurbulenceNoise(std::uint64_t seed)
    : seed_(seed), stream_(calc_run_seed(seed ^ kTurbulenceSeedSalt, 0)) {}

std::array<double, 6> TurbulenceNoise::draw(double h) {
  const double scale = 1.0 / std::sqrt(h);
  std::array<double, 6> n{};
  for (double& v : n) {
    v = stream_.normal() * scale;
  }
  return n;
}

}  // namespace uavdyn
