// Fuzzing harness: YAML config parsing (config::Node::from_string: syntax, duplicate keys,
// the top-level mapping) and a declared-key reader on the result (geometry::read_lut_options
// and finish(): conversions, checks, unknown keys).
#include "core/config.hpp"
#include "core/error.hpp"
#include "geometry/lut.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto node = graceloop::config::Node::from_string(text, "fuzz.yaml");
    graceloop::geometry::read_lut_options(node);
    node.finish();
  } catch (const graceloop::Error&) {
  }
  return 0;
}
