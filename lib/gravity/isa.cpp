// Choice of the gravity kernels' instruction set (see isa.hpp): what the CPU supports
// (__builtin_cpu_supports, which also checks that the OS saves the vector registers), the
// request of GRACELOOP_ISA, and the table of each compiled copy. Compiled for the baseline
// like the rest of the library: nothing here executes a copy's code.
#include "gravity/isa.hpp"

#include <spdlog/spdlog.h>

#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "gravity/kernels.hpp"

namespace graceloop::gravity {

namespace {

#if !GRACELOOP_GRAVITY_NATIVE
/// The features the avx2 copy is compiled with (-mavx2 -mfma).
bool cpu_has_avx2() { return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"); }

/// The features the avx512 copy is compiled with (-mavx512f -mavx512dq -mavx512vl -mavx512bw,
/// with AVX2 and FMA).
bool cpu_has_avx512() {
  return cpu_has_avx2() && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
}
#endif

std::string names(const std::vector<Isa>& paths) {
  std::string s;
  for (Isa p : paths) s += (s.empty() ? "" : ", ") + std::string(isa_name(p));
  return s;
}

/// The decision of active_isa(), logged once.
Isa decide() {
  const char* request = std::getenv("GRACELOOP_ISA");
  const std::vector<Isa> supported = supported_isas();
  const auto [isa, note] = choose_isa(request, supported);
  if (!note.empty()) spdlog::warn("{}", note);
  if (isa == Isa::native)
    spdlog::info("gravity kernels: native (the one copy of a native build)");
  else
    spdlog::info("gravity kernels: {} ({}; this CPU runs {})", isa_name(isa),
                 request && *request ? "forced by GRACELOOP_ISA" : "the best this build and CPU have", names(supported));
  return isa;
}

}  // namespace

const char* isa_name(Isa isa) {
  switch (isa) {
    case Isa::sse2: return "sse2";
    case Isa::avx2: return "avx2";
    case Isa::avx512: return "avx512";
    case Isa::native: return "native";
  }
  return "?";
}

std::vector<Isa> supported_isas() {
#if GRACELOOP_GRAVITY_NATIVE
  return {Isa::native};
#else
  __builtin_cpu_init();  // a caller may run before the CPU model is initialised (static initialisers)
  std::vector<Isa> paths;
  if (cpu_has_avx512()) paths.push_back(Isa::avx512);
  if (cpu_has_avx2()) paths.push_back(Isa::avx2);
  paths.push_back(Isa::sse2);
  return paths;
#endif
}

IsaChoice choose_isa(const char* request, const std::vector<Isa>& supported) {
  GRACELOOP_REQUIRE(!supported.empty(), "no kernel path supported");
  if (!request || !*request) return {supported.front(), ""};
  if (supported.front() == Isa::native)
    return {Isa::native,
            "GRACELOOP_ISA=" + std::string(request) + " ignored: this is a native build (GRACELOOP_NATIVE), with one path"};
  for (Isa p : supported)
    if (request == std::string(isa_name(p))) return {p, ""};
  bool known = false;
  for (Isa p : {Isa::avx512, Isa::avx2, Isa::sse2}) known = known || request == std::string(isa_name(p));
  throw InputError({"environment variable GRACELOOP_ISA"},
                   "'" + std::string(request) + "' " + (known ? "is above what this CPU supports" : "is not one of avx512, avx2, sse2") +
                       "; this CPU supports " + names(supported) + " (unset it for the best)");
}

Isa active_isa() {
  static const Isa isa = decide();
  return isa;
}

namespace detail {

const Kernels& kernels(Isa isa) {
#if GRACELOOP_GRAVITY_NATIVE
  GRACELOOP_REQUIRE(isa == Isa::native, "a native build has the native kernels only");
  return isa_native::table;
#else
  GRACELOOP_REQUIRE(isa != Isa::native, "a portable build has no native kernels");
  GRACELOOP_REQUIRE(isa != Isa::avx512 || cpu_has_avx512(), "the AVX-512 kernels need a CPU with AVX-512");
  GRACELOOP_REQUIRE(isa != Isa::avx2 || cpu_has_avx2(), "the AVX2 kernels need a CPU with AVX2 and FMA");
  return isa == Isa::avx512 ? isa_avx512::table : isa == Isa::avx2 ? isa_avx2::table : isa_sse2::table;
#endif
}

}  // namespace detail

}  // namespace graceloop::gravity
