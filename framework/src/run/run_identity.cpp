#include "run/run_identity.hpp"

#include <filesystem>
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

// A parameter's value as the identity compares it: a file or folder by its absolute path, so that
// `-i photos/` and `-i ./photos` name one run.
std::string compared_value(const PlanNode& n, const std::string& name, const ParamValue& value) {
  const ParamSpec* spec = n.type->contract.find_param(name);
  const auto* text = std::get_if<std::string>(&value);
  if (spec == nullptr || spec->path == PathKind::none || text == nullptr || text->empty()) return vp::to_string(value);
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(std::filesystem::absolute(*text, ec), ec);
  return ec ? *text : canonical.string();
}

}  // namespace

std::string run_identity(const Plan& plan, const Registry& registry) {
  std::string out = "pipeline\t" + one_line(plan.name) + "\n";
  std::set<std::string> plugins;
  auto describe = [&](const PlanNode& n) {
    out += one_line(n.id) + "\t" + n.type->type + "\n";
    // A sink's parameters say where results go (for the one keeping the identity, this very
    // file), not what they are: only its type and wiring count.
    if (n.kind() != NodeKind::sink) {
      for (const auto& [name, value] : n.params.values()) {
        out += one_line(n.id) + "." + name + "\t" + one_line(compared_value(n, name, value)) + "\n";
      }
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
