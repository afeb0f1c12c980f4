#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <vp/error.hpp>
#include <vp/files.hpp>

namespace vp {
namespace fs = std::filesystem;

namespace {
std::string errno_text() { return std::strerror(errno); }

void make_parent(const fs::path& path) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  if (ec) throw Error("cannot create folder '" + path.parent_path().string() + "': " + ec.message());
}

// What a path names now: nothing or a regular file, written to a temporary file renamed over it;
// a FIFO or a character device, written into as a stream (`--trace /dev/stdout`, a pipe to
// another program), never replaced; anything else (a folder, a socket, a block device) is refused.
enum class Target { file, stream };

Target target_of(const fs::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || S_ISREG(st.st_mode)) return Target::file;
  if (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode)) return Target::stream;
  const char* what = S_ISDIR(st.st_mode) ? "a folder" : S_ISSOCK(st.st_mode) ? "a socket" : "a block device";
  throw Error("cannot write '" + path.string() + "': it is " + what +
              " (an output is a regular file, a FIFO or a character device)");
}

void rename_or_throw(const fs::path& from, const fs::path& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) {
    throw Error("cannot rename '" + from.string() + "' to '" + to.string() + "': " + errno_text());
  }
}
}  // namespace

void write_file_atomically(const fs::path& path, std::string_view bytes) {
  if (target_of(path) == Target::stream) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) throw Error("cannot write '" + path.string() + "': " + errno_text());
    const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size() && std::fflush(f) == 0;
    const std::string why = ok ? std::string() : errno_text();
    if (std::fclose(f) != 0 || !ok) throw Error("cannot write '" + path.string() + "': " + why);
    return;
  }
  make_parent(path);
  fs::path tmp = path;
  // Unique per process and per call: the views of an item are written from several threads.
  static std::atomic<unsigned> next{0};
  tmp += ".tmp" + std::to_string(::getpid()) + "." + std::to_string(next++);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) throw Error("cannot write '" + path.string() + "': " + errno_text());
  // No fsync: the rename alone guarantees that a killed or interrupted run never leaves a
  // truncated file under the final name; syncing every file would also survive power loss, at
  // four times the cost per small image (docs/PERFORMANCE.md).
  bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size() && std::fflush(f) == 0;
  std::string why = ok ? std::string() : errno_text();
  if (std::fclose(f) != 0 && ok) {
    ok = false;
    why = errno_text();
  }
  if (ok && std::rename(tmp.c_str(), path.c_str()) != 0) {
    ok = false;
    why = errno_text();
  }
  if (!ok) {
    std::remove(tmp.c_str());
    throw Error("cannot write '" + path.string() + "': " + why);
  }
}

std::string lowercase_extension(const fs::path& file) {
  std::string e = file.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

fs::path path_inside(const fs::path& dir, const fs::path& relative) {
  if (relative.empty() || relative.is_absolute() ||
      std::any_of(relative.begin(), relative.end(), [](const fs::path& part) { return part == ".."; })) {
    throw Error("'" + relative.string() + "' would write outside '" + dir.string() + "'");
  }
  return dir / relative;
}

PartialFile::PartialFile(fs::path final_path) : final_(std::move(final_path)) {
  partial_ = final_;
  if (target_of(final_) == Target::file) {
    partial_ += ".partial";
    make_parent(final_);
  }
  file_ = std::fopen(partial_.c_str(), "wb");
  if (file_ == nullptr) throw Error("cannot write '" + partial_.string() + "': " + errno_text());
}

PartialFile::~PartialFile() {
  if (file_ != nullptr) std::fclose(file_);
}

void PartialFile::write_line(std::string_view line) {
  if (file_ == nullptr) throw Error("'" + partial_.string() + "' is already closed");
  bool ok = std::fwrite(line.data(), 1, line.size(), file_) == line.size() && std::fputc('\n', file_) != EOF;
  // Flushed per record: a crash loses at most the record being written, never an earlier one.
  ok = ok && std::fflush(file_) == 0;
  if (!ok) throw Error("cannot write '" + partial_.string() + "': " + errno_text());
}

void PartialFile::commit() {
  if (file_ == nullptr) return;
  if (partial_ == final_) {  // a stream: nothing to sync or rename
    const bool ok = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!ok) throw Error("cannot write '" + final_.string() + "': " + errno_text());
    return;
  }
  bool ok = ::fsync(fileno(file_)) == 0;
  ok = std::fclose(file_) == 0 && ok;
  file_ = nullptr;
  if (!ok) throw Error("cannot write '" + partial_.string() + "': " + errno_text());
  rename_or_throw(partial_, final_);
}

void PartialFile::abandon() {
  if (file_ != nullptr) std::fclose(file_);
  file_ = nullptr;
}

}  // namespace vp
