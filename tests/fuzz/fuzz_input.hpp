// Fuzzing harnesses of graceloop's readers (tests/fuzz, docs/faults.md): each harness defines
// LLVMFuzzerTestOneInput, which feeds the bytes to one reader. An InputError (or any
// graceloop::Error) is the expected refusal of bad input; anything else (a crash, a
// sanitizer report, another exception, a hang) is a finding.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace graceloop::fuzz {

/// The bytes written to a file of this process (readers take paths), with the given suffix.
inline std::filesystem::path as_file(const std::uint8_t* data, std::size_t size, const std::string& suffix) {
  const auto path = std::filesystem::temp_directory_path() / ("graceloop-fuzz-" + std::to_string(::getpid()) + suffix);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace graceloop::fuzz
