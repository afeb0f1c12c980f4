#pragma once
// Writing output files so that an interrupted run never leaves a truncated file that looks
// complete: everything is written to a temporary file next to the target and renamed over it.
// This holds when the process is killed; only PartialFile::commit also syncs to disk (power loss).
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vp/error.hpp>
#include <vp/export.hpp>

namespace vp {

// Writes `bytes` to `path` atomically, creating parent folders. A FIFO or a character device at
// `path` (/dev/stdout, a pipe) is written into instead, never replaced; a folder, socket or block
// device is refused. Throws vp::Error naming the file.
VP_API void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

// `dir / relative`, where `relative` comes from data (an item's key, a view's name): throws
// vp::Error if it is absolute or climbs out of `dir` with "..". Keys with '/' make subfolders.
VP_API std::filesystem::path path_inside(const std::filesystem::path& dir, const std::filesystem::path& relative);

// The file's extension in lower case (".png" for "scan.PNG"), for choosing how to read it.
VP_API std::string lowercase_extension(const std::filesystem::path& file);

// A file written line by line (for streams of records) that only takes its final name on commit().
// Until then it lives at `<path>.partial`, flushed after every write, so a crash leaves whole
// records in a file whose name says it is incomplete. A FIFO or a character device at `path` is
// written into directly (commit() closes it); a folder, socket or block device is refused.
class VP_API PartialFile {
 public:
  explicit PartialFile(std::filesystem::path final_path);
  ~PartialFile();
  PartialFile(const PartialFile&) = delete;
  PartialFile& operator=(const PartialFile&) = delete;

  void write_line(std::string_view line);
  // Renames `<path>.partial` to `<path>`.
  void commit();
  // Leaves `<path>.partial` in place.
  void abandon();

  const std::filesystem::path& partial_path() const { return partial_; }

 private:
  std::filesystem::path final_;
  std::filesystem::path partial_;
  std::FILE* file_ = nullptr;  // a FIFO or a character device is written into: partial_ == final_
};

}  // namespace vp
