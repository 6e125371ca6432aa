// Reproducible standard normal numbers, independent of how many ranks draw them.
//
// z_n ~ N(0,1) for every (signed) index n of a stream from Random123's Philox4x64-10 (Salmon
// et al. 2011, SC'11): counter = n div 4, key = (seed, first 64 bits of
// SHA-256("scenario/satellite/instrument/axis")); Box-Muller by r123::boxmuller. Any number
// can be drawn on its own, so a block of a stream depends only on its indices. The noise
// series (sensors/noise.hpp) and the seeded model errors (tides/ocean.hpp) draw from it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace graceloop {

/// What a random stream is keyed by.
struct StreamKey {
  std::uint64_t seed = 0;
  std::string scenario, satellite, instrument, axis;
};

/// Standard normal samples z_n of one stream.
class GaussianStream {
 public:
  explicit GaussianStream(const StreamKey& key);
  /// z_first .. z_{first+count-1} [1].
  std::vector<double> samples(std::int64_t first, long count) const;

 private:
  std::uint64_t key0_, key1_;
};

}  // namespace graceloop
