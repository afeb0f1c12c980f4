// `vpipe describe TYPE`: everything a pipeline author needs to use a stage, from its contract.
#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <vp/log.hpp>

#include "commands.hpp"
#include "pipeline/param_values.hpp"
#include "pipeline/suggest.hpp"
#include "util/join.hpp"

namespace vp::cli {

namespace {

std::string default_text(const ParamSpec& p) {
  return p.default_value ? "default " + to_string(*p.default_value) : "required";
}

// Choices, numeric bounds or the kind of path, for the parameter table.
std::string allowed_text(const ParamSpec& p) {
  if (!p.choices.empty()) return engine::join(p.choices, "|");
  if (p.path != PathKind::none) return to_string(p.path);
  return engine::range_text(p);
}

// How instances of the type are scheduled, in the words of docs/pipelines.md.
std::string scheduling_text(const engine::NodeType& e) {
  switch (e.kind) {
    case engine::NodeKind::sink: return "one instance; every item, failed ones included, in input order";
    case engine::NodeKind::source: return "lists the items once; loads them per worker (items in parallel)";
    case engine::NodeKind::stage: break;
  }
  switch (e.contract.execution()) {
    case Execution::per_worker:
      return "per worker (items in parallel); once per run when every input comes from a once-per-run stage";
    case Execution::serial: return to_string(Execution::serial);
    case Execution::once_per_run: return to_string(Execution::once_per_run);
  }
  return "?";
}

nlohmann::json port_json(const PortSpec& p) {
  return {{"name", p.name}, {"type", p.type}, {"doc", p.doc}, {"required", p.required}};
}

nlohmann::json param_json(const ParamSpec& p) {
  nlohmann::json j = {{"name", p.name}, {"type", to_string(p.type)}, {"doc", p.doc}, {"required", !p.default_value}};
  if (p.default_value) {
    std::visit([&](const auto& v) { j["default"] = v; }, *p.default_value);
  }
  if (p.min) j["min"] = *p.min;
  if (p.max) j["max"] = *p.max;
  if (!p.choices.empty()) j["choices"] = p.choices;
  if (p.path != PathKind::none) j["must_exist"] = to_string(p.path);
  return j;
}

// Rows of cells printed as columns as wide as their widest cell, the last cell unpadded.
void print_table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& row : rows) {
    width.resize(std::max(width.size(), row.size()));
    for (std::size_t c = 0; c + 1 < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  }
  for (const auto& row : rows) {
    std::string line = " ";
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += " " + row[c];
      if (c + 1 < row.size()) line += std::string(width[c] - row[c].size() + 1, ' ');
    }
    std::printf("%s\n", line.c_str());
  }
}

void print_ports(const char* title, const std::vector<PortSpec>& ports, const Contract& c) {
  std::printf("\n%s:\n", title);
  std::vector<std::vector<std::string>> rows;
  for (const PortSpec& p : ports) rows.push_back({p.name, p.type, (p.required ? "" : "(optional) ") + p.doc});
  if (c.accepts_any_inputs() && std::string(title) == "Inputs") {
    rows.push_back({"<any name>", "<any type>", c.any_inputs_doc()});
  }
  if (rows.empty()) std::printf("  none\n");
  print_table(rows);
}

int describe_node(const engine::NodeType& e, bool json) {
  const Contract& c = e.contract;
  if (json) {
    nlohmann::json j = {{"type", e.type},
                        {"kind", engine::to_string(e.kind)},
                        {"plugin", e.plugin},
                        {"file", e.file},
                        {"doc", c.doc()},
                        {"execution", scheduling_text(e)},
                        {"inputs", nlohmann::json::array()},
                        {"outputs", nlohmann::json::array()},
                        {"params", nlohmann::json::array()},
                        {"rules", nlohmann::json::array()}};
    for (const PortSpec& p : c.inputs()) j["inputs"].push_back(port_json(p));
    for (const PortSpec& p : c.outputs()) j["outputs"].push_back(port_json(p));
    for (const ParamSpec& p : c.params()) j["params"].push_back(param_json(p));
    for (const SettingsRule& r : c.rules()) j["rules"].push_back(r.doc);
    if (c.accepts_any_inputs()) j["any_inputs"] = c.any_inputs_doc();
    std::printf("%s\n", j.dump(2).c_str());
    return kOk;
  }
  std::printf("%s  (%s from plugin '%s', %s)\n\n  %s\n\n  scheduling: %s\n", e.type.c_str(), engine::to_string(e.kind),
              e.plugin.c_str(), e.file.c_str(), c.doc().c_str(), scheduling_text(e).c_str());
  if (e.kind != engine::NodeKind::source) print_ports("Inputs", c.inputs(), c);
  if (e.kind != engine::NodeKind::sink) print_ports("Outputs", c.outputs(), c);
  std::printf("\nParameters:\n");
  if (c.params().empty()) std::printf("  none\n");
  std::vector<std::vector<std::string>> rows;
  for (const ParamSpec& p : c.params()) {
    rows.push_back({p.name, to_string(p.type), default_text(p), allowed_text(p), p.doc});
  }
  print_table(rows);
  if (!c.rules().empty()) {
    std::printf("\nRules (checked by vpipe validate):\n");
    for (const SettingsRule& r : c.rules()) std::printf("  %s\n", r.doc.c_str());
  }
  return kOk;
}

int describe_payload(const engine::TypeEntry& t, bool json) {
  const TypeInfo& info = *t.info;
  const TypeInfo& shown = info.element != nullptr ? *info.element : info;
  bool drawable = shown.draw != nullptr;
  if (json) {
    std::printf(
        "%s\n",
        nlohmann::json{
            {"type", info.name}, {"kind", "payload"}, {"doc", info.doc}, {"file", t.file}, {"drawable", drawable}}
            .dump(2)
            .c_str());
    return kOk;
  }
  std::printf("%s  (payload type, from %s)\n\n  %s\n\n  drawable: %s\n", info.name, t.file.c_str(), info.doc,
              drawable ? "yes (vpipe run --tap STAGE.PORT writes it as images)"
                       : "no (it has no to_image, so --tap cannot show it)");
  if (info.element == nullptr) std::printf("  per view: %s\n", info.views().name);
  return kOk;
}

}  // namespace

int describe_command(const std::string& type, bool json) {
  auto registry = load_registry_for({type}, !json);
  if (const engine::NodeType* e = registry->find_node_type(type)) return describe_node(*e, json);
  if (const engine::TypeEntry* t = registry->find_payload_type(type)) return describe_payload(*t, json);
  std::vector<std::string> names = registry->node_type_names();
  for (const auto& [name, entry] : registry->payload_types()) names.push_back(name);
  host_log::error("unknown type '" + type + "'" + engine::did_you_mean(type, names) + " (`vpipe plugins` lists them)");
  return kInvalid;
}

}  // namespace vp::cli
