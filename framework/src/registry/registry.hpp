#pragma once
// The registry of payload types, node types (stages, sources, sinks) and the plugins that provided
// them (or were rejected).
#include <map>
#include <memory>
#include <string>
#include <vector>
#include <vp/plugin.hpp>

#include "registry/node_kind.hpp"

namespace vp::engine {

// The `file` of what the host itself registers (the SDK's payload types).
inline constexpr const char* kBuiltIn = "built-in";

// A stage, source or sink type: its contract and how to make an instance.
struct NodeType {
  std::string type;
  NodeKind kind = NodeKind::stage;
  Contract contract;
  StageFactory make_stage = nullptr;    // for stages
  SourceFactory make_source = nullptr;  // for sources
  SinkFactory make_sink = nullptr;      // for sinks
  std::string plugin;                   // the plugin's name
  std::string file;                     // the .so it came from (kBuiltIn for the host's own)
};

// A registered payload type. Every type T comes with its vp.Views<T>, registered with it.
struct TypeEntry {
  const TypeInfo* info = nullptr;
  std::string file;
};

struct PluginRecord {
  std::string file;
  std::string name, version, description, build_tag;
  std::uint32_t abi_major = 0, abi_minor = 0;
  bool loaded = false;
  std::string reason;  // why it was rejected
  std::vector<std::string> node_types;
  std::vector<std::string> payload_types;  // without the vp.Views<T> that come with them
};

// One plugin's declarations, collected but not yet registered.
struct StagedPlugin {
  std::string name, file;
  std::vector<NodeType> nodes;
  std::vector<const TypeInfo*> types;
};

// Runs a plugin's registration function into a StagedPlugin. Throws vp::Error if it throws or
// declares something malformed.
StagedPlugin stage_plugin(const std::string& name, const std::string& file, void (*register_fn)(Registrar&));

class Registry {
 public:
  // A registry that knows the SDK's own payload types (vp.Image, vp.Measurements, ...).
  Registry();
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  // Registers plugins together, so that one may use payload types another declares whatever the
  // order. Each is all or nothing: the result holds, per plugin, why it was not registered (a
  // name taken, a port of an unknown type), or an empty string when it was.
  std::vector<std::string> add_plugins(std::vector<StagedPlugin> plugins);
  // One plugin; throws vp::Error with the reason if it cannot be registered.
  void add_plugin(const std::string& name, const std::string& file, void (*register_fn)(Registrar&));
  void add_record(PluginRecord record) { plugins_.push_back(std::move(record)); }

  const NodeType* find_node_type(std::string_view type) const;
  const TypeEntry* find_payload_type(std::string_view name) const;
  std::vector<std::string> node_type_names() const;
  std::vector<std::string> drawable_types() const;
  const std::map<std::string, NodeType, std::less<>>& node_types() const { return nodes_; }
  const std::map<std::string, TypeEntry, std::less<>>& payload_types() const { return types_; }
  const std::vector<PluginRecord>& plugins() const { return plugins_; }
  PluginRecord* find_plugin(std::string_view name);

 private:
  std::map<std::string, NodeType, std::less<>> nodes_;
  std::map<std::string, TypeEntry, std::less<>> types_;
  std::vector<PluginRecord> plugins_;
};

}  // namespace vp::engine
