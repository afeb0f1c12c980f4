#pragma once
// Files written whole or not at all: through a hidden file beside the target, renamed over it, so
// that an interrupted run leaves no truncated file that looks complete.
#include <filesystem>
#include <string>
#include <vp/error.hpp>

namespace vp::voxel {

// Calls write(partial) to write a hidden file beside `path` (ending in `extension`, which VTK's
// writers would otherwise append; write returns whether it succeeded), then renames it over `path`.
// Throws vp::Error naming `path` when either fails.
template <class Write>
void write_atomically(const std::filesystem::path& path, const char* extension, Write&& write) {
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  const std::filesystem::path partial = path.parent_path() / ("." + path.filename().string() + ".partial" + extension);
  if (!write(partial)) {
    std::filesystem::remove(partial, ec);
    throw Error("cannot write '" + path.string() + "'");
  }
  std::filesystem::rename(partial, path, ec);
  if (ec) {
    std::filesystem::remove(partial, ec);
    throw Error("cannot write '" + path.string() + "': " + ec.message());
  }
}

}  // namespace vp::voxel
