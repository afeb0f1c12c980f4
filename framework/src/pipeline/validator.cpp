#include "pipeline/validator.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <unordered_map>

#include "pipeline/graph.hpp"
#include "pipeline/param_values.hpp"
#include "pipeline/suggest.hpp"
#include "util/join.hpp"

namespace vp::engine {

namespace {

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

std::string views_of(const std::string& type) { return "vp.Views<" + type + ">"; }

// Why `value` is not the path `kind` asks for, or "".
std::string path_problem(PathKind kind, const std::string& value) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(value, ec);
  if (!fs::exists(st)) return "'" + value + "' does not exist";
  if (kind == PathKind::file && !fs::is_regular_file(st)) return "'" + value + "' is not a file";
  if (kind == PathKind::folder && !fs::is_directory(st)) return "'" + value + "' is not a folder";
  return {};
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
    maps_.resize(doc_.maps.size());
    map_of_.assign(specs_.size(), -1);

    check_ids();
    for (std::size_t i = 0; i < specs_.size(); ++i) node_index_.emplace(specs_[i]->id, i);  // the first of an id
    for (std::size_t m = 0; m < doc_.maps.size(); ++m) {
      if (!doc_.maps[m].id.empty()) map_index_.emplace(doc_.maps[m].id, static_cast<int>(m));
    }
    for (std::size_t i = 0; i < specs_.size(); ++i) map_of_[i] = find_map(specs_[i]->map);
    for (std::size_t i = 0; i < specs_.size(); ++i) resolve(i);
    for (std::size_t i = 0; i < specs_.size(); ++i) assign_outputs(i);
    for (std::size_t m = 0; m < maps_.size(); ++m) resolve_map(m);
    for (std::size_t i = 0; i < specs_.size(); ++i) wire(i);
    std::vector<std::size_t> order = order_units();
    decide_runs_once(order);  // its errors come with the others, all at once
    if (doc_.source && doc_.sinks.empty()) {
      diag_.warning(doc_.source->at, "", "the pipeline has no sinks: results are computed and then discarded");
    }
    if (diag_.has_errors()) return std::nullopt;
    return plan(order);
  }

 private:
  bool is_map_unit(std::size_t unit) const { return unit >= specs_.size(); }
  std::size_t unit_of(std::size_t node) const {
    return map_of_[node] >= 0 ? specs_.size() + static_cast<std::size_t>(map_of_[node]) : node;
  }
  const std::string& unit_id(std::size_t unit) const {
    return is_map_unit(unit) ? doc_.maps[unit - specs_.size()].id : specs_[unit]->id;
  }

  void check_ids() {
    std::map<std::string, std::string> first;  // id -> where it was first used, for the message
    auto check = [&](const std::string& id, const SourceLocation& at, const std::string& label, bool is_source) {
      if (id.empty()) return;
      auto [it, inserted] = first.emplace(id, is_source ? "the source" : "line " + std::to_string(at.line));
      if (!inserted) diag_.error(at, label, "duplicate stage id '" + id + "' (already used by " + it->second + ")");
    };
    for (const NodeSpec* s : specs_) check(s->id, s->id_at, s->label(), s->kind == NodeKind::source);
    for (const MapSpec& m : doc_.maps) check(m.id, m.id_at, m.id, false);
  }

  void resolve(std::size_t i) {
    const NodeSpec& s = *specs_[i];
    PlanNode& n = nodes_[i];
    n.id = s.id;
    n.map = map_of_[i];
    if (s.type.empty()) {
      diag_.error(s.type_at, s.id, "no 'type' given (`vpipe plugins` lists the types)");
      return;
    }
    const NodeType* e = registry_.find_node_type(s.type);
    if (e == nullptr) {
      std::vector<std::string> same_kind;
      for (const auto& [type, entry] : registry_.node_types()) {
        if (entry.kind == s.kind) same_kind.push_back(type);
      }
      std::string hint = did_you_mean(s.type, same_kind);
      if (hint.empty()) hint = did_you_mean(s.type, registry_.node_type_names());
      if (hint.empty()) hint = " (run `vpipe plugins` to list the stage types)";
      diag_.error(s.type_at, s.id, std::string("unknown ") + to_string(s.kind) + " type '" + s.type + "'" + hint);
      return;
    }
    if (e->kind != s.kind) {
      diag_.error(s.type_at, s.id,
                  "'" + s.type + "' is a " + to_string(e->kind) + ", not a " + to_string(s.kind) + ": " +
                      where_listed(e->kind));
      return;
    }
    n.type = e;
    n.params = read_params(s, e->contract);
  }

  Params read_params(const NodeSpec& s, const Contract& c) {
    std::map<std::string, ParamValue, std::less<>> values;
    bool complete = true;  // every value known and sound: the stage's rules can judge them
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
        complete = false;
        continue;
      }
      if (p.placeholder) {  // vpipe validate without the variable's value: judged when a run has it
        complete = false;
        if (spec->type == ParamType::string) values[p.name] = p.text;
        continue;
      }
      ParamValue v;
      if (std::string err = parse_param(*spec, p.text, v); !err.empty()) {
        diag_.error(p.value_at, s.label(), "parameter '" + p.name + "': " + err);
        complete = false;
        continue;
      }
      if (spec->path != PathKind::none && !p.text.empty()) {
        if (std::string why = path_problem(spec->path, p.text); !why.empty()) {
          diag_.error(p.value_at, s.label(),
                      "parameter '" + p.name + "': " + why + " (it must be " + to_string(spec->path) + ")");
        }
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
        complete = false;
      }
    }
    Params params(std::move(values), &c.params());
    if (complete) check_rules(s, c, params);
    return params;
  }

  // The stage's own rules over its settings, reported where the parameter they name is set.
  void check_rules(const NodeSpec& s, const Contract& c, const Params& params) {
    for (const SettingsRule& rule : c.rules()) {
      ParamProblem problem;
      try {
        problem = rule.check(params);
      } catch (const std::exception& e) {
        problem = {"", "checking '" + rule.doc + "' failed: " + e.what()};
      }
      if (!problem) continue;
      auto set = std::find_if(s.params.begin(), s.params.end(),
                              [&](const ParamSetting& p) { return p.name == problem.param; });
      SourceLocation where = set != s.params.end() ? set->value_at : s.at;
      std::string what = problem.param.empty() ? "" : "parameter '" + problem.param + "': ";
      diag_.error(where, s.label(), what + problem.message);
    }
  }

  void assign_outputs(std::size_t i) {
    PlanNode& n = nodes_[i];
    if (n.type == nullptr) return;
    for (const PortSpec& out : n.type->contract.outputs()) {
      int slot = static_cast<int>(slot_types_.size());
      if (n.map < 0) {
        slot_types_.push_back(out.type);
        n.outputs.push_back({out.name, slot, false});
        continue;
      }
      // Inside a map: a slot per view, gathered after the views into the item's vp.Views<T>.
      PlanMap& m = maps_[static_cast<std::size_t>(n.map)];
      int local = static_cast<int>(m.local_types.size());
      m.local_types.push_back(out.type);
      slot_types_.push_back(views_of(out.type));
      n.outputs.push_back({out.name, local, true});
      const TypeEntry* element = registry_.find_payload_type(out.type);
      if (element == nullptr || element->info->collect == nullptr) {
        diag_.error(specs_[i]->type_at, specs_[i]->label(),
                    "output '" + out.name + "' is " + out.type +
                        ", a set of views itself: a stage that makes one cannot run in a map (maps do not nest)");
      }
      m.gather.push_back({local, slot, element != nullptr ? element->info : nullptr});
    }
  }

  std::size_t find_node(const std::string& id) const {
    auto it = node_index_.find(id);
    return it != node_index_.end() ? it->second : specs_.size();
  }
  int find_map(const std::string& id) const {
    auto it = map_index_.find(id);
    return it != map_index_.end() ? it->second : -1;
  }

  // What an unknown producer's name may have meant: the ids of the stages and maps, listed once.
  Suggestions& producer_suggestions() {
    if (!producer_suggestions_) {
      std::vector<std::string> ids;
      for (const NodeSpec* o : specs_) {
        if (o->kind != NodeKind::sink) ids.push_back(o->id);
      }
      for (const MapSpec& m : doc_.maps) ids.push_back(m.id);
      producer_suggestions_.emplace(std::move(ids));
    }
    return *producer_suggestions_;
  }

  // The node and output port a wire names, or nullopt after reporting why there is none.
  struct Producer {
    std::size_t node;
    const PortBinding* port;
  };
  std::optional<Producer> producer_of(const Wire& w, const std::string& what, const std::string& label) {
    std::size_t j = find_node(w.from_node);
    if (j == specs_.size()) {
      diag_.error(w.value_at, label,
                  what + ": unknown stage '" + w.from_node + "' in '" + w.from_node + "." + w.from_port + "'" +
                      producer_suggestions().did_you_mean(w.from_node));
      return std::nullopt;
    }
    if (specs_[j]->kind == NodeKind::sink) {
      diag_.error(w.value_at, label, what + ": '" + w.from_node + "' is a sink and has no outputs");
      return std::nullopt;
    }
    const PlanNode& producer = nodes_[j];
    if (producer.type == nullptr) return std::nullopt;  // its unknown type is reported already
    auto out = std::find_if(producer.outputs.begin(), producer.outputs.end(),
                            [&](const PortBinding& b) { return b.port == w.from_port; });
    if (out == producer.outputs.end()) {
      std::vector<std::string> outs;
      for (const PortBinding& b : producer.outputs) outs.push_back(b.port);
      std::string hint = did_you_mean(w.from_port, outs);
      if (hint.empty()) hint = outs.empty() ? " (it has no outputs)" : " (its outputs: " + join(outs) + ")";
      diag_.error(w.value_at, label,
                  what + ": stage '" + producer.label() + "' has no output '" + w.from_port + "'" + hint);
      return std::nullopt;
    }
    return Producer{j, &*out};
  }

  void resolve_map(std::size_t m) {
    const MapSpec& spec = doc_.maps[m];
    PlanMap& map = maps_[m];
    map.id = spec.id;
    map.over_text = spec.over.from_node + "." + spec.over.from_port;
    if (spec.over.from_node.empty()) return;  // reported by the reader
    if (find_map(spec.over.from_node) >= 0) {
      diag_.error(spec.over.value_at, spec.id, "map: a map cannot run over another map's views");
      return;
    }
    auto from = producer_of(spec.over, "map", spec.id);
    if (!from) return;
    if (map_of_[from->node] == static_cast<int>(m)) {
      diag_.error(spec.over.value_at, spec.id, "map: '" + map.over_text + "' runs inside this map");
      return;
    }
    map.over = slot_of(*from);
    const std::string& type = slot_types_[static_cast<std::size_t>(map.over)];
    const TypeEntry* entry = registry_.find_payload_type(type);
    if (entry == nullptr || entry->info->element == nullptr) {
      diag_.error(spec.over.value_at, spec.id,
                  "map: '" + map.over_text + "' provides " + type +
                      ", not a set of views to map over (a vp.Views<...>, such as source.views)");
      map.over = -1;
      return;
    }
    map.each = static_cast<int>(map.local_types.size());
    map.local_types.push_back(entry->info->element->name);
    unit_edges_.push_back({unit_of(from->node), specs_.size() + m});
    over_node_[m] = from->node;
  }

  // The item slot an output is read from outside its map (its gathered vp.Views<T> when it runs
  // in one).
  int slot_of(const Producer& from) const {
    if (!from.port->local) return from.port->slot;
    for (const PlanMap::Gather& g : maps_[static_cast<std::size_t>(map_of_[from.node])].gather) {
      if (g.local == from.port->slot) return g.slot;
    }
    throw Error("internal error: an output in a map is not gathered");
  }

  void wire(std::size_t i) {
    const NodeSpec& s = *specs_[i];
    PlanNode& n = nodes_[i];
    for (const Wire& w : s.inputs) {
      const PortSpec* port = nullptr;
      if (n.type != nullptr) {
        const Contract& c = n.type->contract;
        port = c.find_input(w.port);
        if (port == nullptr && !c.accepts_any_inputs()) {
          std::string hint = did_you_mean(w.port, names_of(c.inputs()));
          if (hint.empty()) {
            hint = " (its inputs: " + (c.inputs().empty() ? std::string("none") : join(names_of(c.inputs()))) + ")";
          }
          diag_.error(w.port_at, s.label(), "'" + s.type + "' has no input '" + w.port + "'" + hint);
          continue;
        }
      }
      const std::string what = "input '" + w.port + "'";
      PortBinding binding{w.port, -1, false};
      std::string provided;
      if (int m = find_map(w.from_node); m >= 0) {
        const PlanMap& map = maps_[static_cast<std::size_t>(m)];
        if (w.from_port != "each") {
          diag_.error(w.value_at, s.label(),
                      what + ": map '" + map.id + "' has one output, 'each' (each view's value)" +
                          did_you_mean(w.from_port, {"each"}));
          continue;
        }
        if (map_of_[i] != m) {
          diag_.error(
              w.value_at, s.label(),
              what + ": '" + map.id + ".each' is only defined for the stages listed under map '" + map.id + "'");
          continue;
        }
        if (map.each < 0) continue;  // the map's own problem is reported already
        binding.slot = map.each;
        binding.local = true;
        provided = map.local_types[static_cast<std::size_t>(map.each)];
        depends_on_each_.insert(i);
      } else {
        auto from = producer_of(w, what, s.label());
        if (!from) continue;
        bool same_map = map_of_[i] >= 0 && map_of_[from->node] == map_of_[i];
        if (same_map) {
          binding.slot = from->port->slot;
          binding.local = true;
          provided = maps_[static_cast<std::size_t>(map_of_[i])].local_types[static_cast<std::size_t>(binding.slot)];
          inner_edges_.push_back({from->node, i});
        } else {
          binding.slot = slot_of(*from);
          provided = slot_types_[static_cast<std::size_t>(binding.slot)];
          if (s.kind != NodeKind::sink) unit_edges_.push_back({unit_of(from->node), unit_of(i)});
        }
        producers_[i].push_back(from->node);
      }
      if (port != nullptr && port->type != provided) {
        std::string hint;
        if (provided == views_of(port->type)) {
          hint = " (one per view: '" + w.from_node + "' runs in a map, so outside it its output is a set of views)";
        }
        diag_.error(w.value_at, s.label(),
                    "type mismatch: " + what + " expects " + port->type + " but '" + w.from_node + "." + w.from_port +
                        "' provides " + provided + hint);
        continue;
      }
      n.inputs.push_back(binding);
    }
    if (n.type == nullptr) return;
    auto wired = [&](const std::string& port) {
      return std::any_of(s.inputs.begin(), s.inputs.end(), [&](const Wire& w) { return w.port == port; });
    };
    for (const PortSpec& p : n.type->contract.inputs()) {
      if (p.required && !wired(p.name)) {
        diag_.error(s.at, s.label(), "missing required input '" + p.name + "' (" + p.type + ": " + p.doc + ")");
      }
    }
    for (const std::vector<std::string>& group : n.type->contract.exclusive_inputs()) {
      if (std::count_if(group.begin(), group.end(), wired) != 1) {
        diag_.error(s.at, s.label(), "connect exactly one of the inputs " + join(group, ", ", "'"));
      }
    }
  }

  // Units are the nodes outside maps and the maps (each with its stages); they are ordered first,
  // then each map's stages among themselves. Returns the units in order.
  std::vector<std::size_t> order_units() {
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < specs_.size(); ++i) {
      if (specs_[i]->kind != NodeKind::sink && map_of_[i] < 0) members.push_back(i);
    }
    for (std::size_t m = 0; m < maps_.size(); ++m) members.push_back(specs_.size() + m);
    GraphOrder top = topological_order(members, unit_edges_);
    for (const std::vector<std::size_t>& cycle : top.cycles) report_cycle(cycle);
    // Each map's stages and the edges between them, sorted out in one pass.
    std::vector<std::vector<std::size_t>> inner(maps_.size());
    std::vector<std::vector<Edge>> edges(maps_.size());
    for (std::size_t i = 0; i < specs_.size(); ++i) {
      if (map_of_[i] >= 0) inner[static_cast<std::size_t>(map_of_[i])].push_back(i);
    }
    for (const Edge& e : inner_edges_) edges[static_cast<std::size_t>(map_of_[e.from])].push_back(e);
    inner_order_.resize(maps_.size());
    for (std::size_t m = 0; m < maps_.size(); ++m) {
      GraphOrder order = topological_order(inner[m], edges[m]);
      for (const std::vector<std::size_t>& cycle : order.cycles) report_cycle(cycle);
      inner_order_[m] = order.order;
    }
    return top.order;
  }

  // `cycle` holds units: nodes, or maps (after the nodes).
  void report_cycle(const std::vector<std::size_t>& cycle) {
    std::string path;
    for (std::size_t k : cycle) path += unit_id(k) + " -> ";
    path += unit_id(cycle.front());
    std::size_t first = *std::min_element(cycle.begin(), cycle.end());
    if (is_map_unit(first)) {
      const MapSpec& m = doc_.maps[first - specs_.size()];
      diag_.error(m.at, m.id, "cycle between stages: " + path);
    } else {
      diag_.error(specs_[first]->at, specs_[first]->label(), "cycle between stages: " + path);
    }
  }

  bool from_once(std::size_t producer) const {
    return map_of_[producer] >= 0 ? maps_[static_cast<std::size_t>(map_of_[producer])].runs_once
                                  : nodes_[producer].runs_once;
  }

  void decide_runs_once(const std::vector<std::size_t>& order) {
    for (std::size_t unit : order) {
      if (!is_map_unit(unit)) {
        decide_node(unit);
        continue;
      }
      const std::size_t m = unit - specs_.size();
      PlanMap& map = maps_[m];
      const MapSpec& spec = doc_.maps[m];
      auto over = over_node_.find(m);
      bool once = over != over_node_.end() && from_once(over->second);
      for (std::size_t i : inner_order_[m]) {
        for (std::size_t p : producers_[i]) {
          if (map_of_[p] != static_cast<int>(m) && !from_once(p)) once = false;
        }
      }
      map.runs_once = once;
      for (std::size_t i : inner_order_[m]) {
        PlanNode& n = nodes_[i];
        const NodeSpec& s = *specs_[i];
        n.runs_once = once;
        if (n.type == nullptr) continue;  // its unknown type is reported already
        if (n.execution() == Execution::serial) {
          diag_.error(s.type_at, s.label(),
                      "a serial stage cannot run in map '" + spec.id +
                          "': it sees items in input order, and a map runs an item's views side by side");
        } else if (n.execution() == Execution::once_per_run) {
          diag_.error(s.type_at, s.label(),
                      "a once-per-run stage cannot run in map '" + spec.id + "': list it outside the map");
        }
        // Stages of the map that need none of its views would run once per view for nothing.
        bool uses_view = depends_on_each_.count(i) > 0;
        for (std::size_t p : producers_[i]) {
          if (map_of_[p] == static_cast<int>(m) && depends_on_each_.count(p)) uses_view = true;
        }
        if (uses_view) {
          depends_on_each_.insert(i);
        } else if (map.each >= 0) {  // (a map whose set is wrong is reported already)
          diag_.error(s.at, s.label(),
                      "uses no view of map '" + spec.id + "' (neither '" + spec.id +
                          ".each' nor a stage that does): list it outside the map");
        }
      }
    }
  }

  void decide_node(std::size_t i) {
    PlanNode& n = nodes_[i];
    const NodeSpec& s = *specs_[i];
    if (n.type == nullptr || s.kind != NodeKind::stage) return;
    const bool all_once =
        std::all_of(producers_[i].begin(), producers_[i].end(), [&](std::size_t p) { return from_once(p); });
    if (n.execution() == Execution::once_per_run) {
      n.runs_once = true;
      for (std::size_t p : producers_[i]) {
        if (from_once(p)) continue;
        auto w =
            std::find_if(s.inputs.begin(), s.inputs.end(), [&](const Wire& x) { return x.from_node == specs_[p]->id; });
        diag_.error(w != s.inputs.end() ? w->value_at : s.at, s.label(),
                    "input '" + (w != s.inputs.end() ? w->port : std::string("?")) +
                        "': a stage that runs once per run cannot take per-item values from '" + specs_[p]->id + "'");
      }
      return;
    }
    n.runs_once = n.execution() == Execution::per_worker && !producers_[i].empty() && all_once;
  }

  Plan plan(const std::vector<std::size_t>& order) {
    Plan plan;
    plan.file = doc_.file;
    plan.name = doc_.name;
    plan.slot_types = slot_types_;
    plan.needed = doc_.needed;
    for (std::size_t unit : order) {
      if (!is_map_unit(unit)) {
        plan.nodes.push_back(std::move(nodes_[unit]));
        continue;
      }
      const std::size_t m = unit - specs_.size();
      for (std::size_t i : inner_order_[m]) {
        maps_[m].nodes.push_back(plan.nodes.size());
        plan.nodes.push_back(std::move(nodes_[i]));
      }
    }
    plan.maps = std::move(maps_);
    for (std::size_t i = 0; i < specs_.size(); ++i) {
      if (specs_[i]->kind == NodeKind::sink) plan.sinks.push_back(std::move(nodes_[i]));
    }
    for (const PlanNode& n : plan.nodes) {
      if (n.type == nullptr) throw Error("internal error: node '" + n.id + "' has no type but no error was reported");
    }
    return plan;
  }

  const PipelineDocument& doc_;
  const Registry& registry_;
  Diagnostics& diag_;
  std::vector<const NodeSpec*> specs_;
  std::vector<PlanNode> nodes_;
  std::vector<PlanMap> maps_;
  std::vector<int> map_of_;  // by node: the map it runs in, or -1
  std::vector<std::string> slot_types_;
  std::map<std::size_t, std::vector<std::size_t>> producers_;  // node -> the nodes it reads from
  std::set<std::size_t> depends_on_each_;
  std::map<std::size_t, std::size_t> over_node_;  // map -> the node whose views it runs over
  std::vector<Edge> unit_edges_, inner_edges_;
  std::vector<std::vector<std::size_t>> inner_order_;
  std::unordered_map<std::string, std::size_t> node_index_;
  std::unordered_map<std::string, int> map_index_;
  std::optional<Suggestions> producer_suggestions_;
};

}  // namespace

std::optional<Plan> validate(const PipelineDocument& doc, const Registry& registry, Diagnostics& diagnostics) {
  return Validator(doc, registry, diagnostics).run();
}

}  // namespace vp::engine
