#pragma once
// Scratch files for tests that write the files they read: a folder per test binary and process
// under the system's temporary folder.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace vp::test {

// `name` in the scratch folder `folder` (created), e.g. scratch_file("png_decode", "cut.png").
inline std::filesystem::path scratch_file(const std::string& folder, const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("vp_" + folder + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

inline void write_file(const std::filesystem::path& file, const std::vector<unsigned char>& bytes) {
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace vp::test
