// What one core of this machine can do at most, measured in the calling process: the limits
// the benchmarks state their figures against (docs/performance.md, "Benchmarks and their
// limits"), so that a figure says how far it is from what the hardware allows, not only how
// long it took. Each limit is measured in the same run as the figure it bounds.
#pragma once

#include <cstddef>

namespace graceloop::test {

/// Peak double-precision rate of one core with 256-bit fused multiply-adds (AVX2 + FMA, the
/// vector width of the gravity kernels on every path that has FMA), from 12 independent FMA
/// chains held in registers, best of 5 passes [GFLOP/s, 2 flops per lane and FMA]; 0 when the
/// CPU has no FMA. On this machine's Zen 4 core (two 256-bit FMA pipes): 16 flops per cycle.
double fma256_peak_gflops();

/// A STREAM-style triad a = b + s c over three arrays of `bytes` together (3 x 8 bytes per
/// element moved: two reads, one write; write-allocate traffic not counted), best of `passes`
/// [GB/s]. With `bytes` the size of a kernel's tables, the bandwidth of the cache level that
/// holds them; with a few hundred MB, of main memory.
double triad_gb_s(std::size_t bytes, int passes = 10);

}  // namespace graceloop::test
