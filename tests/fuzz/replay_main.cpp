// Replays a fuzz corpus (every file of the given folders) through the fuzz target, for CI and for
// compilers without libFuzzer. Exits non-zero if the target reports an inconsistency.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  std::size_t files = 0, bad = 0;
  for (int i = 1; i < argc; ++i) {
    for (const auto& e : std::filesystem::recursive_directory_iterator(argv[i])) {
      if (!e.is_regular_file()) continue;
      std::ifstream in(e.path(), std::ios::binary);
      std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      ++files;
      if (LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()) != 0) {
        ++bad;
        std::fprintf(stderr, "inconsistent result for %s\n", e.path().c_str());
      }
    }
  }
  std::printf("replayed %zu corpus files, %zu inconsistent\n", files, bad);
  return (files == 0 || bad > 0) ? 1 : 0;
}
