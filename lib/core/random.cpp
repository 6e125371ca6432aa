#include "core/random.hpp"

#include <Random123/boxmuller.hpp>
#include <Random123/philox.h>

#include "core/hash.hpp"

namespace graceloop {

namespace {

using Philox = r123::Philox4x64;

std::uint64_t stream_hash(const StreamKey& k) {
  const std::string h = sha256_hex(k.scenario + "/" + k.satellite + "/" + k.instrument + "/" + k.axis);
  return std::stoull(h.substr(0, 16), nullptr, 16);
}

}  // namespace

GaussianStream::GaussianStream(const StreamKey& key) : key0_(key.seed), key1_(stream_hash(key)) {}

std::vector<double> GaussianStream::samples(std::int64_t first, long count) const {
  std::vector<double> z(static_cast<std::size_t>(count));
  const Philox rng;
  const Philox::key_type key = {{key0_, key1_}};
  for (long i = 0; i < count;) {
    const std::int64_t n = first + i;
    // floor division so that negative indices map to their own counters too
    const std::int64_t c = n >= 0 ? n / 4 : -((-n + 3) / 4);
    const Philox::ctr_type ctr = {{static_cast<std::uint64_t>(c), 0, 0, 0}};
    const Philox::ctr_type u = rng(ctr, key);
    const r123::double2 a = r123::boxmuller(u.v[0], u.v[1]);
    const r123::double2 b = r123::boxmuller(u.v[2], u.v[3]);
    const double four[4] = {a.x, a.y, b.x, b.y};
    for (int j = static_cast<int>(n - 4 * c); j < 4 && i < count; ++j, ++i) z[i] = four[j];
  }
  return z;
}

}  // namespace graceloop
