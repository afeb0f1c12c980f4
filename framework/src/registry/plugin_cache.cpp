#include "registry/plugin_cache.hpp"

#include <sys/stat.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vp/files.hpp>
#include <vp/log.hpp>
#include <vp/plugin.hpp>

namespace vp::engine {
namespace fs = std::filesystem;

namespace {

constexpr int kCacheFormat = 2;  // 2: payload types listed with their vp.Views<T>

std::int64_t nanoseconds(const timespec& t) { return std::int64_t{t.tv_sec} * 1'000'000'000 + t.tv_nsec; }

}  // namespace

std::optional<FileStamp> stamp_of(const fs::path& file) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) return std::nullopt;
  return FileStamp{static_cast<std::uintmax_t>(st.st_size), nanoseconds(st.st_mtim), nanoseconds(st.st_ctim)};
}

std::optional<fs::path> PluginCache::default_file() {
  const std::string name = "plugins-abi" + std::to_string(kAbiMajor) + "." + std::to_string(kAbiMinor) + ".json";
  if (const char* env = std::getenv("VP_PLUGIN_CACHE")) {
    if (*env == '\0') return std::nullopt;
    return fs::path(env);
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg == '/') {
    return fs::path(xdg) / "vpipe" / name;
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home == '/') {
    return fs::path(home) / ".cache" / "vpipe" / name;
  }
  return std::nullopt;
}

PluginCache::PluginCache(std::optional<fs::path> file) : file_(std::move(file)) {
  if (!file_) return;
  std::ifstream in(*file_);
  if (!in) return;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.at("format") != kCacheFormat || j.at("build_tag") != VP_BUILD_TAG) return;
    for (const auto& [path, e] : j.at("plugins").items()) {
      CachedPlugin entry;
      const auto& stamp = e.at("stamp");
      entry.stamp = {stamp.at(0).get<std::uintmax_t>(), stamp.at(1).get<std::int64_t>(),
                     stamp.at(2).get<std::int64_t>()};
      entry.name = e.at("name").get<std::string>();
      entry.node_types = e.at("node_types").get<std::vector<std::string>>();
      entry.payload_types = e.at("payload_types").get<std::vector<std::string>>();
      entry.port_types = e.at("port_types").get<std::vector<std::string>>();
      entries_.emplace(path, std::move(entry));
    }
  } catch (const std::exception& e) {
    host_log::debug("plugin cache " + file_->string() + " ignored: " + e.what());
    entries_.clear();
    changed_ = true;  // rewrite it whole
  }
}

const CachedPlugin* PluginCache::find(const std::string& file, const FileStamp& stamp) const {
  auto it = entries_.find(file);
  return it != entries_.end() && it->second.stamp == stamp ? &it->second : nullptr;
}

void PluginCache::remember(const std::string& file, CachedPlugin entry) {
  entries_[file] = std::move(entry);
  changed_ = true;
}

void PluginCache::forget(const std::string& file) { changed_ = entries_.erase(file) > 0 || changed_; }

void PluginCache::save() const {
  if (!file_ || !changed_) return;
  nlohmann::json plugins = nlohmann::json::object();
  for (const auto& [path, e] : entries_) {
    plugins[path] = {{"stamp", {e.stamp.size, e.stamp.mtime_ns, e.stamp.ctime_ns}},
                     {"name", e.name},
                     {"node_types", e.node_types},
                     {"payload_types", e.payload_types},
                     {"port_types", e.port_types}};
  }
  const nlohmann::json j = {{"format", kCacheFormat}, {"build_tag", VP_BUILD_TAG}, {"plugins", plugins}};
  try {
    write_file_atomically(*file_, j.dump(1) + "\n");
  } catch (const std::exception& e) {
    host_log::debug(std::string("plugin cache not written: ") + e.what());
  }
}

}  // namespace vp::engine
