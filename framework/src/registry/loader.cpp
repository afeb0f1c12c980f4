#include "registry/loader.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <sstream>

namespace vp::engine {
namespace fs = std::filesystem;

namespace {

std::string abi_string(std::uint32_t major, std::uint32_t minor) {
  return std::to_string(major) + "." + std::to_string(minor);
}

fs::path executable_dir() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

// Checks the descriptor before anything else in the plugin is called; empty means compatible.
std::string incompatibility(const VpPluginDescriptor& d) {
  const std::string host = abi_string(kAbiMajor, kAbiMinor);
  if (d.abi_major != kAbiMajor) {
    return "incompatible: plugin ABI " + abi_string(d.abi_major, d.abi_minor) + ", vpipe ABI " + host +
           " (major versions differ; rebuild the plugin against this vpipe)";
  }
  if (d.abi_minor > kAbiMinor) {
    return "incompatible: plugin ABI " + abi_string(d.abi_major, d.abi_minor) + " is newer than vpipe ABI " + host +
           " (update vpipe or rebuild the plugin)";
  }
  if (d.build_tag == nullptr || std::string(d.build_tag) != VP_BUILD_TAG) {
    return std::string("incompatible: plugin built with '") + (d.build_tag ? d.build_tag : "(none)") +
           "', vpipe with '" + VP_BUILD_TAG + "'";
  }
  if (d.name == nullptr || *d.name == '\0' || d.version == nullptr || d.register_plugin == nullptr) {
    return "broken descriptor: missing name, version or registration function";
  }
  return {};
}

}  // namespace

std::vector<fs::path> plugin_search_path() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("VP_PLUGIN_PATH")) {
    std::stringstream list(env);
    std::string dir;
    while (std::getline(list, dir, ':')) {
      if (!dir.empty()) dirs.emplace_back(dir);
    }
  }
  fs::path exe = executable_dir();
  if (!exe.empty()) dirs.push_back((exe / VP_PLUGIN_RELDIR).lexically_normal());
  return dirs;
}

void load_plugins(Registry& registry, const std::vector<fs::path>& dirs) {
  std::set<fs::path> seen;
  std::vector<fs::path> files;
  for (const fs::path& dir : dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> here;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (entry.path().extension() == ".so") here.push_back(entry.path());
    }
    std::sort(here.begin(), here.end());
    for (const fs::path& file : here) {
      fs::path canonical = fs::weakly_canonical(file, ec);
      if (seen.insert(ec ? file : canonical).second) files.push_back(file);
    }
  }
  load_plugin_files(registry, files);
}

void load_plugin_files(Registry& registry, const std::vector<fs::path>& files) {
  std::vector<PluginRecord> accepted;  // descriptors checked, registration staged
  std::vector<StagedPlugin> staged;
  for (const fs::path& file : files) {
    PluginRecord record;
    record.file = file.string();
    auto reject = [&](std::string reason) {
      record.reason = std::move(reason);
      registry.add_record(std::move(record));
    };

    // Never dlclose'd: stage objects, payloads and type names live in the library's code.
    void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* err = ::dlerror();
      reject(std::string("cannot be loaded: ") + (err ? err : "unknown dlopen error"));
      continue;
    }
    using EntryFn = const VpPluginDescriptor* (*)();
    auto entry = reinterpret_cast<EntryFn>(::dlsym(handle, VP_PLUGIN_ENTRY));
    if (entry == nullptr) {
      reject("not a vpipe plugin: no '" VP_PLUGIN_ENTRY "' symbol (made by VP_PLUGIN)");
      continue;
    }
    const VpPluginDescriptor* d = entry();
    if (d == nullptr) {
      reject("broken descriptor: " VP_PLUGIN_ENTRY "() returned null");
      continue;
    }
    record.abi_major = d->abi_major;
    record.abi_minor = d->abi_minor;
    if (d->abi_major == kAbiMajor) {  // the layout of the other fields is only known for our major
      record.build_tag = d->build_tag ? d->build_tag : "";
      record.name = d->name ? d->name : "";
      record.version = d->version ? d->version : "";
      record.description = d->description ? d->description : "";
    }
    if (std::string why = incompatibility(*d); !why.empty()) {
      reject(why);
      continue;
    }
    auto same_name = [&](const PluginRecord& p) { return p.name == record.name; };
    const PluginRecord* earlier = registry.find_plugin(record.name);
    if (earlier == nullptr) {
      auto it = std::find_if(accepted.begin(), accepted.end(), same_name);
      if (it != accepted.end()) earlier = &*it;
    }
    if (earlier != nullptr) {
      reject("shadowed by " + earlier->file + " (a plugin named '" + record.name + "' earlier on the search path)");
      continue;
    }
    try {
      staged.push_back(stage_plugin(record.name, record.file, d->register_plugin));
    } catch (const std::exception& ex) {
      reject(ex.what());
      continue;
    }
    accepted.push_back(std::move(record));
  }

  std::vector<std::string> why = registry.add_plugins(std::move(staged));
  for (std::size_t i = 0; i < accepted.size(); ++i) {
    PluginRecord& record = accepted[i];
    record.loaded = why[i].empty();
    record.reason = why[i];
    if (record.loaded) {
      for (const auto& [type, node] : registry.node_types()) {
        if (node.file == record.file) record.node_types.push_back(type);
      }
      for (const auto& [name, type] : registry.payload_types()) {
        if (type.file == record.file && type.info->views != nullptr) record.payload_types.push_back(name);
      }
    }
    registry.add_record(std::move(record));
  }
}

bool load_plugin(Registry& registry, const fs::path& file) {
  load_plugin_files(registry, {file});
  return registry.plugins().back().loaded;
}

}  // namespace vp::engine
