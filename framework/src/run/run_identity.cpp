#include "run/run_identity.hpp"

#include <set>

namespace vp::engine {

namespace {

// One line's value: tabs and line breaks escaped, so that each key and value stays on its line.
std::string one_line(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\\') {
      out += "\\\\";
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

std::string run_identity(const Plan& plan, const Registry& registry) {
  std::string out = "pipeline\t" + one_line(plan.name) + "\n";
  std::set<std::string> plugins;
  auto describe = [&](const PlanNode& n) {
    out += one_line(n.id) + "\t" + n.type->type + "\n";
    for (const auto& [name, value] : n.params.values()) {
      out += one_line(n.id) + "." + name + "\t" + one_line(vp::to_string(value)) + "\n";
    }
    for (const PortBinding& in : n.inputs) {
      out += one_line(n.id) + " <- " + in.port + "\t" + (in.local ? "view slot " : "slot ") + std::to_string(in.slot) +
             "\n";
    }
    plugins.insert(n.type->plugin);
  };
  for (const PlanNode& n : plan.nodes) describe(n);
  for (const PlanNode& n : plan.sinks) describe(n);
  for (const std::string& name : plugins) {
    for (const PluginRecord& p : registry.plugins()) {
      if (p.name == name && p.loaded) out += "plugin " + name + "\t" + one_line(p.version) + "\n";
    }
  }
  return out;
}

}  // namespace vp::engine
