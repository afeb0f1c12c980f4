#include "registry/registry.hpp"

#include <algorithm>
#include <cstring>
#include <functional>
#include <regex>
#include <set>
#include <vp/types/image.hpp>
#include <vp/types/measurements.hpp>

#include "pipeline/param_values.hpp"

namespace vp::engine {

const char* to_string(NodeKind kind) {
  switch (kind) {
    case NodeKind::stage: return "stage";
    case NodeKind::source: return "source";
    case NodeKind::sink: return "sink";
  }
  return "?";
}

namespace {

// Collects one plugin's declarations so that they can be checked before any is committed.
class StagingRegistrar final : public Registrar {
 public:
  std::vector<NodeType> nodes;
  std::vector<const TypeInfo*> types;

 protected:
  void add_stage(std::string type, DeclareFn declare, StageFactory make) override {
    add(std::move(type), NodeKind::stage, declare).make_stage = make;
  }
  void add_source(std::string type, DeclareFn declare, SourceFactory make) override {
    add(std::move(type), NodeKind::source, declare).make_source = make;
  }
  void add_sink(std::string type, DeclareFn declare, SinkFactory make) override {
    add(std::move(type), NodeKind::sink, declare).make_sink = make;
  }
  void add_type(const TypeInfo& info) override {
    if (info.views != nullptr && std::strchr(info.name, '<') != nullptr) {
      throw Error(std::string("payload type name '") + info.name + "' holds '<', which only vp.Views<T> names may");
    }
    if (info.views == nullptr) {
      throw Error(std::string("payload type '") + info.name +
                  "' is a set of views: register its element type, which brings it along");
    }
    types.push_back(&info);
  }

 private:
  NodeType& add(std::string type, NodeKind kind, DeclareFn declare) {
    NodeType e;
    e.type = std::move(type);
    e.kind = kind;
    static const std::regex kTypeName(R"([A-Za-z][A-Za-z0-9_]*(\.[A-Za-z][A-Za-z0-9_]*)+)");
    if (!std::regex_match(e.type, kTypeName)) {
      throw Error("stage type name '" + e.type + "' is not of the form 'namespace.Name'");
    }
    try {
      declare(e.contract);
    } catch (const std::exception& ex) {
      throw Error("declaring stage type '" + e.type + "' failed: " + ex.what());
    }
    nodes.push_back(std::move(e));
    return nodes.back();
  }
};

// Empty when the contract is sound and every port's type is known.
std::string contract_problem(const NodeType& e, const std::function<bool(const std::string&)>& type_known) {
  auto where = [&](const std::string& what) { return "stage type '" + e.type + "': " + what; };
  for (const PortSpec& p : e.contract.inputs()) {
    if (!type_known(p.type)) return where("input '" + p.name + "' has unregistered type '" + p.type + "'");
  }
  for (const PortSpec& p : e.contract.outputs()) {
    if (!type_known(p.type)) return where("output '" + p.name + "' has unregistered type '" + p.type + "'");
  }
  if (e.kind == NodeKind::sink && !e.contract.outputs().empty()) return where("a sink cannot have outputs");
  if (e.kind == NodeKind::source && !e.contract.inputs().empty()) return where("a source cannot have inputs");
  if (e.kind != NodeKind::stage && e.contract.execution() == Execution::once_per_run) {
    return where("only stages can run once per run");
  }
  for (const ParamSpec& p : e.contract.params()) {
    if (p.min && p.max && *p.min > *p.max) return where("parameter '" + p.name + "' has an empty range");
    if ((!p.choices.empty() || p.path != PathKind::none) && p.type != ParamType::string) {
      return where("parameter '" + p.name + "' has choices or names a path but is not a string");
    }
    if (p.default_value) {
      ParamValue parsed;
      if (std::string err = parse_param(p, param_text(*p.default_value), parsed); !err.empty()) {
        return where("the default of parameter '" + p.name + "' is invalid: " + err);
      }
    }
  }
  return {};
}

}  // namespace

StagedPlugin stage_plugin(const std::string& name, const std::string& file, void (*register_fn)(Registrar&)) {
  StagingRegistrar staging;
  try {
    register_fn(staging);
  } catch (const std::exception& ex) {
    throw Error(std::string("registration threw: ") + ex.what());
  } catch (...) {
    throw Error("registration threw a non-standard exception");
  }
  return StagedPlugin{name, file, std::move(staging.nodes), std::move(staging.types)};
}

Registry::Registry() {
  add_plugin("vpipe", kBuiltIn, [](Registrar& r) {
    r.type<Image>();
    r.type<Measurements>();
  });
}

std::vector<std::string> Registry::add_plugins(std::vector<StagedPlugin> plugins) {
  std::vector<std::string> why(plugins.size());
  // Payload types first: each name once, the first plugin (in load order) keeps it.
  std::map<std::string, std::size_t, std::less<>> type_owner;
  auto owner_file = [&](std::string_view type) -> std::string {
    if (const TypeEntry* old = find_payload_type(type)) return old->file;
    auto o = type_owner.find(type);
    return o == type_owner.end() ? std::string() : plugins[o->second].file;
  };
  for (std::size_t i = 0; i < plugins.size(); ++i) {
    std::set<std::string, std::less<>> mine;
    for (const TypeInfo* t : plugins[i].types) {
      if (std::string file = owner_file(t->name); !file.empty()) {
        why[i] = std::string("payload type '") + t->name + "' is already registered by " + file;
      } else if (const NodeType* node = find_node_type(t->name)) {
        why[i] = std::string("payload type '") + t->name + "' has the name of a stage type of " + node->file;
      } else if (!mine.insert(t->name).second) {
        why[i] = std::string("payload type '") + t->name + "' registered twice";
      }
      if (!why[i].empty()) break;
    }
    if (why[i].empty()) {
      for (const TypeInfo* t : plugins[i].types) {
        type_owner.emplace(t->name, i);
        type_owner.emplace(t->views().name, i);  // vp.Views<T> comes with T
      }
    }
  }
  // Then stages, against every type that will be registered; rejecting a plugin withdraws its
  // types, which may reject others, so repeat until nothing changes.
  for (bool changed = true; changed;) {
    changed = false;
    std::map<std::string, std::size_t, std::less<>> node_owner;
    auto type_known = [&](const std::string& name) {
      return find_payload_type(name) != nullptr || type_owner.count(name) > 0;
    };
    for (std::size_t i = 0; i < plugins.size() && !changed; ++i) {
      if (!why[i].empty()) continue;
      std::string problem;
      for (const NodeType& e : plugins[i].nodes) {
        if (const NodeType* old = find_node_type(e.type)) {
          problem = "stage type '" + e.type + "' is already registered by " + old->file;
        } else if (auto o = node_owner.find(e.type); o != node_owner.end()) {
          problem = o->second == i ? "stage type '" + e.type + "' registered twice"
                                   : "stage type '" + e.type + "' is already registered by " + plugins[o->second].file;
        } else if (std::string file = owner_file(e.type); !file.empty()) {
          problem = "stage type '" + e.type + "' has the name of a payload type of " + file;
        } else {
          problem = contract_problem(e, type_known);
          node_owner.emplace(e.type, i);
        }
        if (!problem.empty()) break;
      }
      if (problem.empty()) continue;
      why[i] = problem;
      std::erase_if(type_owner, [&](const auto& kv) { return kv.second == i; });
      changed = true;
    }
  }
  for (std::size_t i = 0; i < plugins.size(); ++i) {
    if (!why[i].empty()) continue;
    for (const TypeInfo* t : plugins[i].types) {
      types_.emplace(t->name, TypeEntry{t, plugins[i].file});
      const TypeInfo& views = t->views();
      types_.emplace(views.name, TypeEntry{&views, plugins[i].file});
    }
    for (NodeType& e : plugins[i].nodes) {
      e.plugin = plugins[i].name;
      e.file = plugins[i].file;
      std::string key = e.type;
      nodes_.emplace(std::move(key), std::move(e));
    }
  }
  return why;
}

void Registry::add_plugin(const std::string& name, const std::string& file, void (*register_fn)(Registrar&)) {
  std::vector<StagedPlugin> one;
  one.push_back(stage_plugin(name, file, register_fn));
  std::string why = add_plugins(std::move(one)).front();
  if (!why.empty()) throw Error(why);
}

const NodeType* Registry::find_node_type(std::string_view type) const {
  auto it = nodes_.find(type);
  return it == nodes_.end() ? nullptr : &it->second;
}

const TypeEntry* Registry::find_payload_type(std::string_view name) const {
  auto it = types_.find(name);
  return it == types_.end() ? nullptr : &it->second;
}

std::vector<std::string> Registry::node_type_names() const {
  std::vector<std::string> out;
  for (const auto& [type, entry] : nodes_) out.push_back(type);
  return out;
}

std::vector<std::string> Registry::drawable_types() const {
  std::vector<std::string> out;
  for (const auto& [name, entry] : types_) {
    if (entry.info->draw != nullptr) out.push_back(name);
  }
  return out;
}

PluginRecord* Registry::find_plugin(std::string_view name) {
  auto it =
      std::find_if(plugins_.begin(), plugins_.end(), [&](const PluginRecord& p) { return p.loaded && p.name == name; });
  return it == plugins_.end() ? nullptr : &*it;
}

}  // namespace vp::engine
