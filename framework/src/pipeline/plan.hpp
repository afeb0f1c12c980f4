#pragma once
// A validated pipeline, ready to run: nodes in topological order with their parameters parsed and
// every port resolved to a value slot of the item being processed (or, inside a map, of the view).
#include <string>
#include <vector>

#include "pipeline/diagnostics.hpp"
#include "pipeline/document.hpp"
#include "registry/registry.hpp"

namespace vp::engine {

struct PortBinding {
  std::string port;
  int slot = -1;
  bool local = false;  // a slot of the view being processed, inside a map; else of the item
};

struct PlanNode {
  std::string id;
  const NodeType* type = nullptr;
  Params params;
  std::vector<PortBinding> inputs;   // connected inputs only
  std::vector<PortBinding> outputs;  // every declared output
  int map = -1;                      // the map (index in Plan::maps) it runs in, once per view
  // Runs once, before the items, its outputs shared by all of them: declared so, or every input
  // comes from a node that runs once (a template set, its edges, its lines...).
  bool runs_once = false;

  NodeKind kind() const { return type->kind; }
  Execution execution() const { return type->contract.execution(); }
  std::string label() const { return id + " (" + type->type + ")"; }
};

// A chain of stages run once per view of a vp.Views<T>, the views in parallel.
struct PlanMap {
  std::string id;
  std::string over_text;                 // "source.views"
  int over = -1;                         // the slot holding the vp.Views<T> it maps over
  int each = -1;                         // the local slot that holds each view's T
  std::vector<std::string> local_types;  // payload type of each local slot
  std::vector<std::size_t> nodes;        // its stages in the order they run (indices in Plan::nodes)
  // Per-view outputs gathered into one vp.Views<T> after the views have run.
  struct Gather {
    int local = -1, slot = -1;
    const TypeInfo* element = nullptr;
  };
  std::vector<Gather> gather;
  bool runs_once = false;
};

struct Plan {
  std::string file;
  std::string name;
  std::vector<PlanNode> nodes;  // topological order, a map's stages together; nodes[0] is the source
  std::vector<PlanMap> maps;
  std::vector<PlanNode> sinks;          // in file order
  std::vector<std::string> slot_types;  // payload type name of each value slot
  std::vector<NeededVariable> needed;   // variables a run needs values for (validate and graph only)
};

}  // namespace vp::engine
