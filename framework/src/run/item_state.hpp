#pragma once
// One item on its way through the graph: its values by slot, its status and its timings, and the
// Context a stage sees while processing it.
#include <string>
#include <vector>
#include <vp/stage.hpp>

#include "pipeline/plan.hpp"
#include "run/trace.hpp"

namespace vp::engine {

struct ItemState {
  std::size_t index = 0;
  ItemSpec spec;
  std::vector<Payload> values;  // by slot
  ItemStatus status = ItemStatus::ok;
  std::string failed_stage, error;
  std::vector<std::string> warnings;
  std::vector<StageTiming> timings;
  std::vector<TraceEvent> trace;

  void fail(const PlanNode& node, std::string message) {
    status = ItemStatus::failed;
    failed_stage = node.label();
    error = std::move(message);
  }
};

class NodeContext final : public Context {
 public:
  NodeContext(const PlanNode& node, ItemState& item, const std::vector<std::string>& slot_types)
      : node_(node), item_(item), slot_types_(slot_types) {}

  const ItemSpec& item() const override { return item_.spec; }
  const Payload* find_input(std::string_view port) const override;
  std::vector<std::string> input_ports() const override;
  void set_output(std::string_view port, Payload value) override;
  void warn(std::string message) override;

 private:
  const PlanNode& node_;
  ItemState& item_;
  const std::vector<std::string>& slot_types_;
};

}  // namespace vp::engine
