#pragma once
// Finds and loads plugin shared libraries into a Registry. Every file that is not loaded is
// recorded with the reason, so `vpipe plugins` can show it; nothing is dropped silently.
#include <filesystem>
#include <vector>

#include "registry/registry.hpp"

namespace vp::engine {

// VP_PLUGIN_PATH's folders (':'-separated), then the plugin folder of this vpipe installation.
std::vector<std::filesystem::path> plugin_search_path();

// Loads every `*.so` in `dirs`, in order (files sorted by name within a folder). The same file
// reached twice is loaded once; a later plugin with the name of a loaded one is shadowed. All are
// registered together, so a plugin may use payload types that a later one declares.
void load_plugins(Registry& registry, const std::vector<std::filesystem::path>& dirs);

// Loads plugin files, recording each outcome in the registry.
void load_plugin_files(Registry& registry, const std::vector<std::filesystem::path>& files);

// Loads one plugin file, recording the outcome in the registry. Returns whether it was loaded.
bool load_plugin(Registry& registry, const std::filesystem::path& file);

}  // namespace vp::engine
