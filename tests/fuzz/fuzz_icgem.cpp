// Fuzzing harness: the ICGEM .gfc reader (gravity::IcgemModel::read), keeping degrees <= 30.
#include "core/error.hpp"
#include "fuzz_input.hpp"
#include "gravity/icgem.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = graceloop::fuzz::as_file(data, size, ".gfc");
  try {
    graceloop::gravity::IcgemModel::read(file, 30);
  } catch (const graceloop::Error&) {
  }
  return 0;
}
