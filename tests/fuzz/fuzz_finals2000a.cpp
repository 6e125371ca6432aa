// Fuzzing harness: the IERS finals2000A reader (frames::EopSeries::read_finals2000a),
// bulletin A and B.
#include "core/error.hpp"
#include "frames/eop.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = graceloop::fuzz::as_file(data, size, ".all");
  for (auto bulletin : {graceloop::frames::Bulletin::A, graceloop::frames::Bulletin::B}) {
    try {
      graceloop::frames::EopSeries::read_finals2000a(file, bulletin);
    } catch (const graceloop::Error&) {
    }
  }
  return 0;
}
