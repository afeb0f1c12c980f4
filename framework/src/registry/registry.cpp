#include "registry/registry.hpp"

#include <algorithm>
#include <atomic>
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
  std::vector<TypeInfo> types;

 protected:
  void add_stage(std::string type, DeclareFn declare, StageFactory make) override {
    StageEntry e;
    e.type = std::move(type);
    e.kind = NodeKind::stage;
    e.make_stage = make;
    add(std::move(e), declare);
  }
  void add_source(std::string type, DeclareFn declare, SourceFactory make) override {
    StageEntry e;
    e.type = std::move(type);
    e.kind = NodeKind::source;
    e.make_source = make;
    add(std::move(e), declare);
  }
  void add_sink(std::string type, DeclareFn declare, SinkFactory make) override {
    StageEntry e;
    e.type = std::move(type);
    e.kind = NodeKind::sink;
    e.make_sink = make;
    add(std::move(e), declare);
  }
  void add_type(const TypeInfo& info) override { types.push_back(info); }

 private:
  void add(StageEntry e, DeclareFn declare) {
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
  }
};

void check_contract(const StageEntry& e, const auto& type_known) {
  auto where = [&](const std::string& what) { return "stage type '" + e.type + "': " + what; };
  for (const PortSpec& p : e.contract.inputs()) {
    if (!type_known(p.type)) throw Error(where("input '" + p.name + "' has unregistered type '" + p.type + "'"));
  }
  for (const PortSpec& p : e.contract.outputs()) {
    if (!type_known(p.type)) throw Error(where("output '" + p.name + "' has unregistered type '" + p.type + "'"));
  }
  if (e.kind == NodeKind::sink && !e.contract.outputs().empty()) throw Error(where("a sink cannot have outputs"));
  if (e.kind == NodeKind::source && !e.contract.inputs().empty()) throw Error(where("a source cannot have inputs"));
  if (e.kind != NodeKind::stage && e.contract.execution() == Execution::once_per_run) {
    throw Error(where("only stages can run once per run"));
  }
  for (const ParamSpec& p : e.contract.params()) {
    if (p.min && p.max && *p.min > *p.max) throw Error(where("parameter '" + p.name + "' has an empty range"));
    if (!p.choices.empty() && p.type != ParamType::string) {
      throw Error(where("parameter '" + p.name + "' has choices but is not a string"));
    }
  }
}

std::atomic<const Registry*> g_active_types{nullptr};

}  // namespace

Registry::Registry() {
  add_plugin("vpipe", kBuiltIn, [](Registrar& r) {
    r.type<Image>();
    r.type<ImageSet>();
    r.type<Measurements>();
  });
}

void Registry::add_plugin(const std::string& name, const std::string& file, void (*register_fn)(Registrar&)) {
  StagingRegistrar staging;
  try {
    register_fn(staging);
  } catch (const std::exception& ex) {
    throw Error(std::string("registration threw: ") + ex.what());
  } catch (...) {
    throw Error("registration threw a non-standard exception");
  }

  std::set<std::string, std::less<>> new_types;
  for (const TypeInfo& t : staging.types) {
    if (const TypeEntry* old = find_type(t.name)) {
      throw Error(std::string("payload type '") + t.name + "' is already registered by " + old->file);
    }
    if (!new_types.insert(t.name).second) throw Error(std::string("payload type '") + t.name + "' registered twice");
  }
  auto type_known = [&](const std::string& n) { return new_types.count(n) > 0 || find_type(n) != nullptr; };
  std::set<std::string> new_stages;
  for (const StageEntry& e : staging.stages) {
    if (const StageEntry* old = find_stage(e.type)) {
      throw Error("stage type '" + e.type + "' is already registered by " + old->file);
    }
    if (!new_stages.insert(e.type).second) throw Error("stage type '" + e.type + "' registered twice");
    check_contract(e, type_known);
  }

  for (const TypeInfo& t : staging.types) types_.emplace(t.name, TypeEntry{t, file});
  for (StageEntry& e : staging.stages) {
    e.plugin = name;
    e.file = file;
    std::string key = e.type;
    stages_.emplace(std::move(key), std::move(e));
  }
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

PluginRecord* Registry::find_plugin(std::string_view name) {
  auto it = std::find_if(plugins_.begin(), plugins_.end(), [&](const PluginRecord& p) { return p.loaded && p.name == name; });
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
