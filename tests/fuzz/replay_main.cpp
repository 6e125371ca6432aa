// Runs a fuzzing harness over files (a committed seed corpus and the inputs of past findings)
// without libFuzzer: the regression test of the default build (tests/fuzz/CMakeLists.txt).
// Usage: fuzz_NAME_replay FILE_OR_DIR...   (exit 0 when every input was handled)
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  std::vector<std::filesystem::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path p(argv[i]);
    if (std::filesystem::is_directory(p)) {
      for (const auto& e : std::filesystem::directory_iterator(p))
        if (e.is_regular_file()) inputs.push_back(e.path());
    } else {
      inputs.push_back(p);
    }
  }
  for (const auto& p : inputs) {
    std::ifstream in(p, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    std::printf("ok: %s (%zu bytes)\n", p.string().c_str(), bytes.size());
  }
  std::printf("%zu inputs handled\n", inputs.size());
  return inputs.empty() ? 1 : 0;
}
