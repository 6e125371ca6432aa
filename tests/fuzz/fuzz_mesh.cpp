// Fuzzing harness: the OBJ and STL mesh readers (geometry::read_mesh); the first byte picks
// the format (even: OBJ, odd: STL, ASCII or binary by content).
#include "core/error.hpp"
#include "fuzz_input.hpp"
#include "geometry/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto file = graceloop::fuzz::as_file(data + 1, size - 1, data[0] % 2 == 0 ? ".obj" : ".stl");
  try {
    graceloop::geometry::read_mesh(file, 1.0);
  } catch (const graceloop::Error&) {
  }
  return 0;
}
