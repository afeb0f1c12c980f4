// `vpipe graph`: the validated pipeline as Graphviz DOT, one box per node, port names and payload
// types on the edges.
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <vp/files.hpp>

#include <vp/log.hpp>

#include "commands.hpp"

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
  // Who writes each item slot: the node and port, or for a gathered slot the stage in the map.
  std::map<int, std::pair<std::string, std::string>> producer;
  for (const engine::PlanNode& n : plan.nodes) {
    for (const engine::PortBinding& b : n.outputs) {
      if (!b.local) producer[b.slot] = {n.id, b.port};
    }
  }
  std::map<std::pair<int, int>, std::pair<std::string, std::string>> local_producer;  // (map, local slot)
  for (std::size_t m = 0; m < plan.maps.size(); ++m) {
    const engine::PlanMap& map = plan.maps[m];
    local_producer[{static_cast<int>(m), map.each}] = {map.id, "each"};
    for (std::size_t i : map.nodes) {
      for (const engine::PortBinding& b : plan.nodes[i].outputs)
        local_producer[{static_cast<int>(m), b.slot}] = {plan.nodes[i].id, b.port};
    }
    for (const engine::PlanMap::Gather& g : map.gather)
      producer[g.slot] = local_producer.at({static_cast<int>(m), g.local});
  }
  std::ostringstream dot;
  dot << "digraph " << quoted(plan.name.empty() ? "pipeline" : plan.name) << " {\n"
      << "  rankdir=LR;\n  node [shape=box, style=rounded, fontname=\"Helvetica\"];\n  edge [fontname=\"Helvetica\", "
         "fontsize=10];\n";
  auto node_line = [&](const engine::PlanNode& n, const char* extra, const char* indent) {
    std::string label = escaped(n.id) + "\\n" + escaped(n.type->type);
    if (n.execution() == Execution::serial) label += "\\n(serial)";
    if (n.runs_once) label += "\\n(once per run)";
    dot << indent << quoted(n.id) << " [label=\"" << label << "\"" << extra << "];\n";
  };
  for (const engine::PlanNode& n : plan.nodes) {
    if (n.map < 0) node_line(n, n.kind() == engine::NodeKind::source ? ", shape=cds" : "", "  ");
  }
  for (std::size_t m = 0; m < plan.maps.size(); ++m) {
    const engine::PlanMap& map = plan.maps[m];
    dot << "  subgraph " << quoted("cluster_" + map.id) << " {\n    label=\"" << escaped(map.id)
        << ": once per view of " << escaped(map.over_text) << (map.runs_once ? " (once per run)" : "")
        << "\";\n    style=dashed;\n";
    dot << "    " << quoted(map.id) << " [label=\"" << escaped(map.id) << ".each\\n"
        << escaped(map.local_types[static_cast<std::size_t>(map.each)]) << "\", shape=ellipse];\n";
    for (std::size_t i : map.nodes) node_line(plan.nodes[i], "", "    ");
    dot << "  }\n";
    const auto& [from, port] = producer.at(map.over);
    dot << "  " << quoted(from) << " -> " << quoted(map.id) << " [label=\"" << escaped(port) << " → each view\\n"
        << escaped(plan.slot_types[static_cast<std::size_t>(map.over)]) << "\"];\n";
  }
  for (const engine::PlanNode& n : plan.sinks) node_line(n, ", shape=folder", "  ");
  auto edges = [&](const engine::PlanNode& n) {
    for (const engine::PortBinding& in : n.inputs) {
      const auto& [from, port] = in.local ? local_producer.at({n.map, in.slot}) : producer.at(in.slot);
      const std::string& type =
          in.local ? plan.maps[static_cast<std::size_t>(n.map)].local_types[static_cast<std::size_t>(in.slot)]
                   : plan.slot_types[static_cast<std::size_t>(in.slot)];
      std::string label = escaped(port) + " → " + escaped(in.port) + "\\n" + escaped(type);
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
  engine::Diagnostics diagnostics;
  LoadedPipeline loaded = load_pipeline(args, true, diagnostics, true);
  if (!loaded.plan) return kInvalid;
  std::string dot = dot_of(*loaded.plan);
  if (out_path.empty()) {
    std::fputs(dot.c_str(), stdout);
  } else {
    write_file_atomically(out_path, dot);
  }
  return kOk;
}

}  // namespace vp::cli
