// `vpipe describe TYPE`: everything a pipeline author needs to use a stage, from its contract.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "pipeline/param_values.hpp"
#include "pipeline/suggest.hpp"
#include "run/log.hpp"
#include "util/join.hpp"

namespace vp::cli {

namespace {

std::string value_text(const ParamSpec& p) { return p.default_value ? to_string(*p.default_value) : "(required)"; }

// Choices or numeric bounds, for the parameter table.
std::string allowed_text(const ParamSpec& p) {
  return p.choices.empty() ? engine::range_text(p) : engine::join(p.choices, "|");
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
  return j;
}

void print_ports(const char* title, const std::vector<PortSpec>& ports) {
  std::printf("\n%s:\n", title);
  if (ports.empty()) std::printf("  none\n");
  for (const PortSpec& p : ports) {
    std::printf("  %-14s %-16s %s%s\n", p.name.c_str(), p.type.c_str(), p.required ? "" : "(optional) ", p.doc.c_str());
  }
}

int describe_stage(const engine::StageEntry& e, bool json) {
  const Contract& c = e.contract;
  if (json) {
    nlohmann::json j = {{"type", e.type},
                        {"kind", engine::to_string(e.kind)},
                        {"plugin", e.plugin},
                        {"file", e.file},
                        {"doc", c.doc()},
                        {"execution", to_string(c.execution())},
                        {"inputs", nlohmann::json::array()},
                        {"outputs", nlohmann::json::array()},
                        {"params", nlohmann::json::array()}};
    for (const PortSpec& p : c.inputs()) j["inputs"].push_back(port_json(p));
    for (const PortSpec& p : c.outputs()) j["outputs"].push_back(port_json(p));
    for (const ParamSpec& p : c.params()) j["params"].push_back(param_json(p));
    if (c.accepts_any_inputs()) j["any_inputs"] = c.any_inputs_doc();
    std::printf("%s\n", j.dump(2).c_str());
    return kOk;
  }
  std::printf("%s  (%s from plugin '%s', %s)\n\n  %s\n\n  scheduling: %s\n", e.type.c_str(), engine::to_string(e.kind),
              e.plugin.c_str(), e.file.c_str(), c.doc().c_str(), to_string(c.execution()));
  if (e.kind != engine::NodeKind::source) print_ports("Inputs", c.inputs());
  if (c.accepts_any_inputs()) std::printf("  %-14s %-16s %s\n", "<any name>", "<any type>", c.any_inputs_doc().c_str());
  if (e.kind != engine::NodeKind::sink) print_ports("Outputs", c.outputs());
  std::printf("\nParameters:\n");
  if (c.params().empty()) std::printf("  none\n");
  for (const ParamSpec& p : c.params()) {
    std::printf("  %-14s %-7s default %-12s %-18s %s\n", p.name.c_str(), to_string(p.type), value_text(p).c_str(),
                allowed_text(p).c_str(), p.doc.c_str());
  }
  return kOk;
}

}  // namespace

int describe_command(const std::string& type, bool json) {
  auto registry = load_registry(!json);
  if (const engine::StageEntry* e = registry->find_stage(type)) return describe_stage(*e, json);
  if (const engine::TypeEntry* t = registry->find_type(type)) {
    bool drawable = t->draw != nullptr;
    if (json) {
      std::printf("%s\n", nlohmann::json{{"type", t->info.name},
                                         {"kind", "payload"},
                                         {"doc", t->info.doc},
                                         {"file", t->file},
                                         {"drawable", drawable}}
                              .dump(2)
                              .c_str());
    } else {
      std::printf("%s  (payload type, from %s)\n\n  %s\n\n  drawable: %s\n", t->info.name, t->file.c_str(), t->info.doc,
                  drawable ? "yes (vpipe run --tap STAGE.PORT writes it as images)"
                           : "no (it has no to_image, so --tap cannot show it)");
    }
    return kOk;
  }
  std::vector<std::string> names = registry->stage_types();
  for (const auto& [name, entry] : registry->types()) names.push_back(name);
  engine::log_error("unknown type '" + type + "'" + engine::did_you_mean(type, names) +
                    " (`vpipe plugins` lists them)");
  return kInvalid;
}

}  // namespace vp::cli
