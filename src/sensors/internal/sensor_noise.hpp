#pragma once
// The sensors' white-noise streams: one NormalStream per sensor (docs/models.md, "Sensors").

#include <cstdint>

#include "uavdyn/core/normal_stream.hpp"

namespace uavdyn::sensors_detail {

/// Salt that sets the sensors' streams apart from the turbulence's (env/turbulence_noise.hpp,
/// salted with "turbulnc"): the ASCII bytes of "sensors" (0x73656e736f7273).
inline constexpr std::uint64_t kSensorSeedSalt = 0x0073656e736f7273ULL;

/// Seed of sensor `index`'s stream from the suite's seed: calc_run_seed(seed ^ kSensorSeedSalt,
/// index), the (index + 1)-th SplitMix64 output from that state (env/turbulence_noise.hpp).
std::uint64_t calc_sensor_stream_seed(std::uint64_t seed, std::uint64_t index);

}  // namespace uavdyn::sensors_detail
