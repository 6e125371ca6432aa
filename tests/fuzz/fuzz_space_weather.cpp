// Fuzzing harness: the CelesTrak space-weather v1.2 reader (atmosphere::SpaceWeather::load).
#include "atmosphere/space_weather.hpp"
#include "core/error.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = graceloop::fuzz::as_file(data, size, ".txt");
  try {
    graceloop::atmosphere::SpaceWeather::load(file);
  } catch (const graceloop::Error&) {
  }
  return 0;
}
