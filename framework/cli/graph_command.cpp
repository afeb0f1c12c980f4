// `vpipe graph`: the validated pipeline as Graphviz DOT, one box per node, port names and payload
// types on the edges.
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <vp/files.hpp>

#include "commands.hpp"
#include "run/log.hpp"

namespace vp::cli {

namespace {

// Text safe inside a DOT double-quoted string.
std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += (c == '\n') ? ' ' : c;
  }
  return out;
}

std::string quoted(const std::string& s) { return "\"" + escaped(s) + "\""; }

std::string dot_of(const engine::Plan& plan) {
  std::map<int, std::pair<std::string, std::string>> producer;  // slot -> (node id, port)
  for (const engine::PlanNode& n : plan.nodes) {
    for (const engine::PortBinding& b : n.outputs) producer[b.slot] = {n.id, b.port};
  }
  std::ostringstream dot;
  dot << "digraph " << quoted(plan.name.empty() ? "pipeline" : plan.name) << " {\n"
      << "  rankdir=LR;\n  node [shape=box, style=rounded, fontname=\"Helvetica\"];\n  edge [fontname=\"Helvetica\", "
         "fontsize=10];\n";
  auto node_line = [&](const engine::PlanNode& n, const char* extra) {
    std::string label = escaped(n.id) + "\\n" + escaped(n.entry->type);
    if (n.execution() == Execution::serial) label += "\\n(serial)";
    if (n.execution() == Execution::once_per_run) label += "\\n(once per run)";
    dot << "  " << quoted(n.id) << " [label=\"" << label << "\"" << extra << "];\n";
  };
  for (const engine::PlanNode& n : plan.nodes) node_line(n, n.role == engine::NodeRole::source ? ", shape=cds" : "");
  for (const engine::PlanNode& n : plan.sinks) node_line(n, ", shape=folder");
  auto edges = [&](const engine::PlanNode& n) {
    for (const engine::PortBinding& in : n.inputs) {
      const auto& [from, port] = producer.at(in.slot);
      std::string label = escaped(port) + " → " + escaped(in.port) + "\\n" +
                          escaped(plan.slot_types[static_cast<std::size_t>(in.slot)]);
      dot << "  " << quoted(from) << " -> " << quoted(n.id) << " [label=\"" << label << "\"];\n";
    }
  };
  for (const engine::PlanNode& n : plan.nodes) edges(n);
  for (const engine::PlanNode& n : plan.sinks) edges(n);
  dot << "}\n";
  return dot.str();
}

}  // namespace

int graph_command(const PipelineArgs& args, const std::string& out_path) {
  auto registry = load_registry(true);
  engine::Diagnostics diagnostics;
  std::optional<engine::Plan> plan = load_plan(*registry, args, true, diagnostics, true);
  if (!plan) return kInvalid;
  std::string dot = dot_of(*plan);
  if (out_path.empty()) {
    std::fputs(dot.c_str(), stdout);
  } else {
    write_file_atomically(out_path, dot);
  }
  return kOk;
}

}  // namespace vp::cli
