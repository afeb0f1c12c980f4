#include <cstdio>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "util/join.hpp"

namespace vp::cli {

namespace {
std::string abi(const engine::PluginRecord& p) {
  return std::to_string(p.abi_major) + "." + std::to_string(p.abi_minor);
}

// Payload type names, those --tap can draw marked.
std::string types_text(const engine::Registry& registry, const std::vector<std::string>& names) {
  std::vector<std::string> marked;
  for (const std::string& n : names) {
    const engine::TypeEntry* t = registry.find_payload_type(n);
    marked.push_back(t != nullptr && t->info->draw != nullptr ? n + " (drawable)" : n);
  }
  return engine::join(marked);
}

}  // namespace

int plugins_command(bool json) {
  auto registry = load_registry(false);
  const auto& plugins = registry->plugins();
  if (json) {
    nlohmann::json loaded = nlohmann::json::array(), rejected = nlohmann::json::array();
    for (const engine::PluginRecord& p : plugins) {
      nlohmann::json j = {
          {"file", p.file}, {"name", p.name}, {"version", p.version}, {"abi", abi(p)}, {"build_tag", p.build_tag}};
      if (p.loaded) {
        j["description"] = p.description;
        j["stages"] = p.node_types;
        j["types"] = p.payload_types;
        loaded.push_back(j);
      } else {
        j["reason"] = p.reason;
        rejected.push_back(j);
      }
    }
    std::printf("%s\n", nlohmann::json{{"abi", std::to_string(kAbiMajor) + "." + std::to_string(kAbiMinor)},
                                       {"build_tag", VP_BUILD_TAG},
                                       {"drawable_types", registry->drawable_types()},
                                       {"loaded", loaded},
                                       {"rejected", rejected}}
                            .dump(2)
                            .c_str());
    return kOk;
  }
  std::printf("vpipe %s, plugin ABI %u.%u, build %s\n", VP_VERSION, kAbiMajor, kAbiMinor, VP_BUILD_TAG);
  std::vector<std::string> builtin;
  for (const auto& [name, type] : registry->payload_types()) {
    if (type.file == engine::kBuiltIn && type.info->views != nullptr) builtin.push_back(name);
  }
  std::printf("built-in payload types: %s\n\n", types_text(*registry, builtin).c_str());
  std::size_t n_loaded = 0;
  for (const engine::PluginRecord& p : plugins) {
    if (!p.loaded) continue;
    ++n_loaded;
    std::printf("%s %s  (ABI %s)  %s\n", p.name.c_str(), p.version.c_str(), abi(p).c_str(), p.file.c_str());
    if (!p.description.empty()) std::printf("    %s\n", p.description.c_str());
    for (engine::NodeKind kind : {engine::NodeKind::source, engine::NodeKind::stage, engine::NodeKind::sink}) {
      std::vector<std::string> names;
      for (const std::string& t : p.node_types) {
        if (registry->find_node_type(t)->kind == kind) names.push_back(t);
      }
      std::string title = std::string(engine::to_string(kind)) + "s:";
      if (!names.empty()) std::printf("    %-8s %s\n", title.c_str(), engine::join(names).c_str());
    }
    if (!p.payload_types.empty())
      std::printf("    %-8s %s\n", "types:", types_text(*registry, p.payload_types).c_str());
  }
  if (n_loaded == 0)
    std::printf("no plugins loaded (search path: $VP_PLUGIN_PATH, then the installation's plugin folder)\n");
  bool header = false;
  for (const engine::PluginRecord& p : plugins) {
    if (p.loaded) continue;
    if (!header) std::printf("\nnot loaded:\n");
    header = true;
    const char* what = p.reason.rfind("shadowed", 0) == 0 ? "SHADOWED" : "REJECTED";
    std::printf("%s %s: %s\n", what, p.file.c_str(), p.reason.c_str());
  }
  return kOk;
}

}  // namespace vp::cli
