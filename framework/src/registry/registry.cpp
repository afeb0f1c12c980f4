#include "registry/registry.hpp"

#include "pipeline/param_values.hpp"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <functional>
#include <regex>
#include <set>
#include <vp/types/image.hpp>
#include <vp/types/measurements.hpp>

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
  std::vector<StageEntry> stages;
  std::vector<TypeEntry> types;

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
  void add_type(const TypeInfo& info) override { types.push_back(TypeEntry{info, nullptr, {}}); }
  void add_type_drawing(const char* type, DrawFn draw) override {
    auto it = std::find_if(types.begin(), types.end(),
                           [&](const TypeEntry& t) { return std::strcmp(t.info.name, type) == 0; });
    if (it == types.end()) throw Error(std::string("payload type '") + type + "' has a drawing but was not registered");
    it->draw = draw;
  }

 private:
  StageEntry& add(std::string type, NodeKind kind, DeclareFn declare) {
    StageEntry e;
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
    stages.push_back(std::move(e));
    return stages.back();
  }
};

// Empty when the contract is sound and every port's type is known.
std::string contract_problem(const StageEntry& e, const std::function<bool(const std::string&)>& type_known) {
  auto where = [&](const std::string& what) { return "stage type '" + e.type + "': " + what; };
  for (const PortSpec& p : e.contract.inputs()) {
    if (!type_known(p.type)) return where("input '" + p.name + "' has unregistered type '" + p.type + "'");
  }
  for (const PortSpec& p : e.contract.outputs()) {
    if (!type_known(p.type)) return where("output '" + p.name + "' has unregistered type '" + p.type + "'");
  }
  if (e.kind == NodeKind::sink && !e.contract.outputs().empty()) return where("a sink cannot have outputs");
  if (e.kind == NodeKind::source && !e.contract.inputs().empty()) return where("a source cannot have inputs");
  if (e.kind != NodeKind::stage && e.contract.execution() == Execution::once_per_run)
    return where("only stages can run once per run");
  for (const ParamSpec& p : e.contract.params()) {
    if (p.min && p.max && *p.min > *p.max) return where("parameter '" + p.name + "' has an empty range");
    if (!p.choices.empty() && p.type != ParamType::string)
      return where("parameter '" + p.name + "' has choices but is not a string");
    if (p.default_value) {
      ParamValue parsed;
      if (std::string err = parse_param(p, param_text(*p.default_value), parsed); !err.empty()) {
        return where("the default of parameter '" + p.name + "' is invalid: " + err);
      }
    }
  }
  return {};
}

std::atomic<const Registry*> g_active_types{nullptr};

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
  return StagedPlugin{name, file, std::move(staging.stages), std::move(staging.types)};
}

Registry::Registry() {
  add_plugin("vpipe", kBuiltIn, [](Registrar& r) {
    r.type<Image>();
    r.type<ImageSet>();
    r.type<Measurements>();
  });
}

Registry::~Registry() {
  const Registry* self = this;
  g_active_types.compare_exchange_strong(self, nullptr);
}

std::vector<std::string> Registry::add_plugins(std::vector<StagedPlugin> plugins) {
  std::vector<std::string> why(plugins.size());
  // Payload types first: each name once, the first plugin (in load order) keeps it.
  std::map<std::string, std::size_t, std::less<>> type_owner;
  for (std::size_t i = 0; i < plugins.size(); ++i) {
    std::set<std::string, std::less<>> mine;
    for (const TypeEntry& entry : plugins[i].types) {
      const TypeInfo& t = entry.info;
      if (const TypeEntry* old = find_type(t.name)) {
        why[i] = std::string("payload type '") + t.name + "' is already registered by " + old->file;
      } else if (auto o = type_owner.find(t.name); o != type_owner.end()) {
        why[i] = std::string("payload type '") + t.name + "' is already registered by " + plugins[o->second].file;
      } else if (!mine.insert(t.name).second) {
        why[i] = std::string("payload type '") + t.name + "' registered twice";
      }
      if (!why[i].empty()) break;
    }
    if (why[i].empty()) {
      for (const std::string& t : mine) type_owner.emplace(t, i);
    }
  }
  // Then stages, against every type that will be registered; rejecting a plugin withdraws its
  // types, which may reject others, so repeat until nothing changes.
  for (bool changed = true; changed;) {
    changed = false;
    std::map<std::string, std::size_t, std::less<>> stage_owner;
    auto type_known = [&](const std::string& n) { return find_type(n) != nullptr || type_owner.count(n) > 0; };
    for (std::size_t i = 0; i < plugins.size() && !changed; ++i) {
      if (!why[i].empty()) continue;
      std::string problem;
      for (const StageEntry& e : plugins[i].stages) {
        if (const StageEntry* old = find_stage(e.type)) {
          problem = "stage type '" + e.type + "' is already registered by " + old->file;
        } else if (auto o = stage_owner.find(e.type); o != stage_owner.end()) {
          problem = o->second == i ? "stage type '" + e.type + "' registered twice"
                                   : "stage type '" + e.type + "' is already registered by " + plugins[o->second].file;
        } else {
          problem = contract_problem(e, type_known);
          stage_owner.emplace(e.type, i);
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
    for (TypeEntry& t : plugins[i].types) {
      t.file = plugins[i].file;
      types_.emplace(t.info.name, std::move(t));
    }
    for (StageEntry& e : plugins[i].stages) {
      e.plugin = plugins[i].name;
      e.file = plugins[i].file;
      std::string key = e.type;
      stages_.emplace(std::move(key), std::move(e));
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

const StageEntry* Registry::find_stage(std::string_view type) const {
  auto it = stages_.find(type);
  return it == stages_.end() ? nullptr : &it->second;
}

const TypeEntry* Registry::find_type(std::string_view name) const {
  auto it = types_.find(name);
  return it == types_.end() ? nullptr : &it->second;
}

std::vector<std::string> Registry::stage_types() const {
  std::vector<std::string> out;
  for (const auto& [type, entry] : stages_) out.push_back(type);
  return out;
}

std::vector<std::string> Registry::drawable_types() const {
  std::vector<std::string> out;
  for (const auto& [name, entry] : types_) {
    if (entry.draw != nullptr) out.push_back(name);
  }
  return out;
}

PluginRecord* Registry::find_plugin(std::string_view name) {
  auto it =
      std::find_if(plugins_.begin(), plugins_.end(), [&](const PluginRecord& p) { return p.loaded && p.name == name; });
  return it == plugins_.end() ? nullptr : &*it;
}

void set_active_types(const Registry* registry) { g_active_types.store(registry); }

}  // namespace vp::engine

namespace vp {

void write_json(const Payload& payload, JsonWriter& out) {
  const engine::Registry* registry = engine::g_active_types.load();
  const engine::TypeEntry* type = registry != nullptr ? registry->find_type(payload.type()) : nullptr;
  if (payload.empty()) {
    out.null();
  } else if (type == nullptr) {
    out.begin_object();
    out.field("type", payload.type());
    out.end_object();
  } else {
    type->info.to_json(payload.raw(), out);
  }
}

}  // namespace vp
