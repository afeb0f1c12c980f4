#pragma once
// What each plugin file provides, remembered between runs so that a command loads only the plugins
// its pipeline names (as GStreamer's registry cache does). An entry holds for one file as it was:
// its size, modification and status-change times; a file that differs in any is loaded again to
// learn what it provides. Only files that loaded and registered are remembered: a rejected one is
// tried (and reported) every time.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace vp::engine {

// What tells one state of a file from another.
struct FileStamp {
  std::uintmax_t size = 0;
  std::int64_t mtime_ns = 0, ctime_ns = 0;
  bool operator==(const FileStamp&) const = default;
};

// The stamp of `file` now; nullopt if it cannot be read.
std::optional<FileStamp> stamp_of(const std::filesystem::path& file);

struct CachedPlugin {
  FileStamp stamp;
  std::string name;                        // the plugin's name (the first on the search path wins)
  std::vector<std::string> node_types;     // stages, sources and sinks it registers
  std::vector<std::string> payload_types;  // payload types it registers, each with its vp.Views<T>
  std::vector<std::string> port_types;     // payload types its ports carry (others' included)
};

class PluginCache {
 public:
  // The cache file: $VP_PLUGIN_CACHE if set (empty: no cache), else
  // $XDG_CACHE_HOME/vpipe/ (or ~/.cache/vpipe/) plugins-abi<major>.<minor>.json.
  static std::optional<std::filesystem::path> default_file();

  // Reads `file`; a missing, unreadable or corrupt file, or one written by a vpipe of another
  // build, is an empty cache.
  explicit PluginCache(std::optional<std::filesystem::path> file);

  // The entry for `file` if it was made for the file as `stamp` says it is now.
  const CachedPlugin* find(const std::string& file, const FileStamp& stamp) const;
  void remember(const std::string& file, CachedPlugin entry);
  void forget(const std::string& file);

  // Writes the cache back (atomically) if it changed; a cache that cannot be written is skipped
  // with a debug message, as the run does not need it.
  void save() const;

 private:
  std::optional<std::filesystem::path> file_;
  std::map<std::string, CachedPlugin> entries_;
  bool changed_ = false;
};

}  // namespace vp::engine
