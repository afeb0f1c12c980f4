#pragma once
// A validated pipeline, ready to run: nodes in topological order with their parameters parsed and
// every port resolved to a value slot of the item being processed.
#include <string>
#include <vector>

#include "pipeline/diagnostics.hpp"
#include "pipeline/document.hpp"
#include "registry/registry.hpp"

namespace vp::engine {

struct PortBinding {
  std::string port;
  int slot = -1;
};

struct PlanNode {
  std::string id;
  const StageEntry* entry = nullptr;
  NodeRole role = NodeRole::stage;
  Params params;
  std::vector<PortBinding> inputs;   // connected inputs only
  std::vector<PortBinding> outputs;  // every declared output

  Execution execution() const { return entry->contract.execution(); }
  std::string label() const { return id + " (" + entry->type + ")"; }
};

struct Plan {
  std::string file;
  std::string name;
  std::vector<PlanNode> nodes;          // topological order; nodes[0] is the source
  std::vector<PlanNode> sinks;          // in file order
  std::vector<std::string> slot_types;  // payload type name of each value slot
};

}  // namespace vp::engine
