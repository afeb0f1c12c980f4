#include "pipeline/validator.hpp"

#include <algorithm>
#include <map>

#include "pipeline/graph.hpp"
#include "pipeline/param_values.hpp"
#include "pipeline/suggest.hpp"
#include "util/join.hpp"

namespace vp::engine {

namespace {

std::string role_name(NodeRole role) {
  switch (role) {
    case NodeRole::source: return "source";
    case NodeRole::stage: return "stage";
    case NodeRole::sink: return "sink";
  }
  return "?";
}

NodeKind kind_for(NodeRole role) {
  switch (role) {
    case NodeRole::source: return NodeKind::source;
    case NodeRole::stage: return NodeKind::stage;
    case NodeRole::sink: return NodeKind::sink;
  }
  return NodeKind::stage;
}

const char* where_listed(NodeKind kind) {
  switch (kind) {
    case NodeKind::source: return "it belongs under 'source:'";
    case NodeKind::stage: return "it belongs under 'stages:'";
    case NodeKind::sink: return "it belongs under 'sinks:'";
  }
  return "";
}

std::vector<std::string> names_of(const auto& specs) {
  std::vector<std::string> out;
  for (const auto& s : specs) out.push_back(s.name);
  return out;
}

class Validator {
 public:
  Validator(const PipelineDocument& doc, const Registry& registry, Diagnostics& d)
      : doc_(doc), registry_(registry), diag_(d) {}

  std::optional<Plan> run() {
    if (doc_.source) specs_.push_back(&*doc_.source);
    for (const NodeSpec& n : doc_.stages) specs_.push_back(&n);
    for (const NodeSpec& n : doc_.sinks) specs_.push_back(&n);

    nodes_.resize(specs_.size());
    check_ids();
    for (std::size_t i = 0; i < specs_.size(); ++i) resolve(i);
    for (std::size_t i = 0; i < specs_.size(); ++i) assign_outputs(i);
    for (std::size_t i = 0; i < specs_.size(); ++i) wire(i);
    std::vector<std::size_t> order = order_stages();
    if (doc_.source && doc_.sinks.empty()) {
      diag_.warning(doc_.source->at, "", "the pipeline has no sinks: results are computed and then discarded");
    }
    if (diag_.has_errors()) return std::nullopt;
    for (const PlanNode& n : nodes_) {
      if (n.entry == nullptr) throw Error("internal error: node '" + n.id + "' has no type but no error was reported");
    }

    Plan plan;
    plan.file = doc_.file;
    plan.name = doc_.name;
    plan.slot_types = slot_types_;
    for (std::size_t i : order) plan.nodes.push_back(std::move(nodes_[i]));
    for (std::size_t i = 0; i < specs_.size(); ++i) {
      if (specs_[i]->role == NodeRole::sink) plan.sinks.push_back(std::move(nodes_[i]));
    }
    return plan;
  }

 private:
  void check_ids() {
    std::map<std::string, const NodeSpec*> first;
    for (const NodeSpec* s : specs_) {
      if (s->id.empty()) continue;
      auto [it, inserted] = first.emplace(s->id, s);
      if (!inserted) {
        std::string prior =
            it->second->role == NodeRole::source ? "the source" : "line " + std::to_string(it->second->id_at.line);
        diag_.error(s->id_at, s->label(), "duplicate stage id '" + s->id + "' (already used by " + prior + ")");
      }
    }
  }

  void resolve(std::size_t i) {
    const NodeSpec& s = *specs_[i];
    PlanNode& n = nodes_[i];
    n.id = s.id;
    n.role = s.role;
    if (s.type.empty()) {
      diag_.error(s.type_at, s.id, "no 'type' given (`vpipe plugins` lists the types)");
      return;
    }
    const StageEntry* e = registry_.find_stage(s.type);
    NodeKind want = kind_for(s.role);
    if (e == nullptr) {
      std::vector<std::string> same_kind;
      for (const auto& [type, entry] : registry_.stages()) {
        if (entry.kind == want) same_kind.push_back(type);
      }
      std::string hint = did_you_mean(s.type, same_kind);
      if (hint.empty()) hint = did_you_mean(s.type, registry_.stage_types());
      if (hint.empty()) hint = " (run `vpipe plugins` to list the stage types)";
      diag_.error(s.type_at, s.id, "unknown " + role_name(s.role) + " type '" + s.type + "'" + hint);
      return;
    }
    if (e->kind != want) {
      diag_.error(s.type_at, s.id,
                  "'" + s.type + "' is a " + to_string(e->kind) + ", not a " + role_name(s.role) + ": " +
                      where_listed(e->kind));
      return;
    }
    n.entry = e;
    n.params = read_params(s, e->contract);
  }

  Params read_params(const NodeSpec& s, const Contract& c) {
    std::map<std::string, ParamValue, std::less<>> values;
    for (const ParamSetting& p : s.params) {
      const ParamSpec* spec = c.find_param(p.name);
      if (spec == nullptr) {
        std::string hint = did_you_mean(p.name, names_of(c.params()));
        if (hint.empty()) hint = " (`vpipe describe " + s.type + "` lists them)";
        diag_.error(p.key_at, s.label(), "unknown parameter '" + p.name + "'" + hint);
        continue;
      }
      if (!p.scalar) {
        diag_.error(p.value_at, s.label(),
                    "parameter '" + p.name + "' must be a single " + to_string(spec->type) + " value");
        continue;
      }
      ParamValue v;
      if (std::string err = parse_param(*spec, p.text, v); !err.empty()) {
        diag_.error(p.value_at, s.label(), "parameter '" + p.name + "': " + err);
        continue;
      }
      values[p.name] = std::move(v);
    }
    for (const ParamSpec& spec : c.params()) {
      if (values.count(spec.name)) continue;
      if (spec.default_value) {
        values[spec.name] = *spec.default_value;
      } else if (std::none_of(s.params.begin(), s.params.end(),
                              [&](const ParamSetting& p) { return p.name == spec.name; })) {
        diag_.error(s.at, s.label(),
                    "missing required parameter '" + spec.name + "' (" + to_string(spec.type) + ": " + spec.doc + ")");
      }
    }
    return Params(std::move(values));
  }

  void assign_outputs(std::size_t i) {
    PlanNode& n = nodes_[i];
    if (n.entry == nullptr) return;
    for (const PortSpec& out : n.entry->contract.outputs()) {
      int slot = static_cast<int>(slot_types_.size());
      slot_types_.push_back(out.type);
      n.outputs.push_back({out.name, slot});
    }
  }

  std::size_t find_node(const std::string& id) const {
    for (std::size_t j = 0; j < specs_.size(); ++j) {
      if (specs_[j]->id == id) return j;
    }
    return specs_.size();
  }

  void wire(std::size_t i) {
    const NodeSpec& s = *specs_[i];
    PlanNode& n = nodes_[i];
    for (const Wire& w : s.inputs) {
      const PortSpec* port = nullptr;
      if (n.entry != nullptr) {
        port = n.entry->contract.find_input(w.port);
        if (port == nullptr && !n.entry->contract.accepts_any_inputs()) {
          std::string hint = did_you_mean(w.port, names_of(n.entry->contract.inputs()));
          if (hint.empty())
            hint = " (its inputs: " +
                   (n.entry->contract.inputs().empty() ? std::string("none")
                                                       : join(names_of(n.entry->contract.inputs()))) +
                   ")";
          diag_.error(w.port_at, s.label(), "'" + s.type + "' has no input '" + w.port + "'" + hint);
          continue;
        }
      }
      std::size_t j = find_node(w.from_node);
      if (j == specs_.size()) {
        std::vector<std::string> ids;
        for (const NodeSpec* o : specs_) {
          if (o->role != NodeRole::sink) ids.push_back(o->id);
        }
        diag_.error(w.value_at, s.label(),
                    "input '" + w.port + "': unknown stage '" + w.from_node + "' in '" + w.from_node + "." +
                        w.from_port + "'" + did_you_mean(w.from_node, ids));
        continue;
      }
      if (specs_[j]->role == NodeRole::sink) {
        diag_.error(w.value_at, s.label(),
                    "input '" + w.port + "': '" + w.from_node + "' is a sink and has no outputs");
        continue;
      }
      const PlanNode& producer = nodes_[j];
      if (producer.entry == nullptr) continue;  // its unknown type is reported already
      auto out = std::find_if(producer.outputs.begin(), producer.outputs.end(),
                              [&](const PortBinding& b) { return b.port == w.from_port; });
      if (out == producer.outputs.end()) {
        std::vector<std::string> outs;
        for (const PortBinding& b : producer.outputs) outs.push_back(b.port);
        std::string hint = did_you_mean(w.from_port, outs);
        if (hint.empty()) hint = outs.empty() ? " (it has no outputs)" : " (its outputs: " + join(outs) + ")";
        diag_.error(
            w.value_at, s.label(),
            "input '" + w.port + "': stage '" + producer.label() + "' has no output '" + w.from_port + "'" + hint);
        continue;
      }
      const std::string& provided = slot_types_[out->slot];
      if (port != nullptr && port->type != provided) {
        diag_.error(w.value_at, s.label(),
                    "type mismatch: input '" + w.port + "' expects " + port->type + " but '" + w.from_node + "." +
                        w.from_port + "' provides " + provided);
        continue;
      }
      if (n.entry != nullptr && n.execution() == Execution::once_per_run &&
          producer.execution() != Execution::once_per_run) {
        diag_.error(w.value_at, s.label(),
                    "input '" + w.port + "': a stage that runs once per run cannot take per-item values from '" +
                        producer.id + "'");
        continue;
      }
      n.inputs.push_back({w.port, out->slot});
      if (s.role != NodeRole::sink) edges_.push_back({j, i});
    }
    if (n.entry == nullptr) return;
    for (const PortSpec& p : n.entry->contract.inputs()) {
      bool wired = std::any_of(s.inputs.begin(), s.inputs.end(), [&](const Wire& w) { return w.port == p.name; });
      if (p.required && !wired) {
        diag_.error(s.at, s.label(), "missing required input '" + p.name + "' (" + p.type + ": " + p.doc + ")");
      }
    }
  }

  std::vector<std::size_t> order_stages() {
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < specs_.size(); ++i) {
      if (specs_[i]->role != NodeRole::sink) members.push_back(i);
    }
    GraphOrder result = topological_order(members, edges_);
    for (const std::vector<std::size_t>& cycle : result.cycles) {
      std::string path;
      for (std::size_t k : cycle) path += specs_[k]->id + " -> ";
      path += specs_[cycle.front()]->id;
      const NodeSpec& first = *specs_[*std::min_element(cycle.begin(), cycle.end())];
      diag_.error(first.at, first.label(), "cycle between stages: " + path);
    }
    return result.order;
  }

  const PipelineDocument& doc_;
  const Registry& registry_;
  Diagnostics& diag_;
  std::vector<const NodeSpec*> specs_;
  std::vector<PlanNode> nodes_;
  std::vector<std::string> slot_types_;
  std::vector<Edge> edges_;
};

}  // namespace

std::optional<Plan> validate(const PipelineDocument& doc, const Registry& registry, Diagnostics& diagnostics) {
  return Validator(doc, registry, diagnostics).run();
}

}  // namespace vp::engine
