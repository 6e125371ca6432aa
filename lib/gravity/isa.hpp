// Instruction-set paths of the gravity kernels (synthesis, all harmonics of a point, the
// design-matrix row): the portable build holds the kernels compiled three times, for AVX-512
// (F, DQ, VL, BW with AVX2 and FMA), for AVX2 + FMA and for the x86-64 baseline (SSE2), and
// runs the best copy the CPU supports; a native build (GRACELOOP_NATIVE) holds one copy,
// compiled with -march=native. The environment variable GRACELOOP_ISA (avx512, avx2, sse2)
// forces a lower path of a portable build, e.g. to compare paths; the choice is made once per
// process, at the first use, and logged then.
#pragma once

#include <string>
#include <vector>

namespace graceloop::gravity {

/// A compiled copy of the kernels. `native`: the only copy of a native build.
enum class Isa { sse2, avx2, avx512, native };

/// "sse2", "avx2", "avx512", "native".
const char* isa_name(Isa isa);

/// The copies of this build that this CPU can run, best first (never empty: sse2 or native
/// is always there).
std::vector<Isa> supported_isas();

/// The path for a request (the value of GRACELOOP_ISA; null or empty: the best of
/// `supported`, which lists the paths best first). A request for a path that is not in
/// `supported` (above the CPU, or unknown) is an InputError naming GRACELOOP_ISA, the value
/// and the paths the CPU supports. A native build has one path: any request is ignored
/// (`note` says so; otherwise it is empty).
struct IsaChoice {
  Isa isa;
  std::string note;  ///< a warning for the log, or empty
};
IsaChoice choose_isa(const char* request, const std::vector<Isa>& supported);

/// The process's path: choose_isa(getenv("GRACELOOP_ISA"), supported_isas()), decided and
/// logged (spdlog, info) at the first call; later calls return the same path.
Isa active_isa();

}  // namespace graceloop::gravity
