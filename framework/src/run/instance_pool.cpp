#include "run/instance_pool.hpp"

#include "util/join.hpp"

namespace vp::engine {

std::unique_ptr<Stage> open_stage(const PlanNode& node) {
  std::unique_ptr<Stage> instance =
      node.kind() == NodeKind::source ? node.type->make_source() : node.type->make_stage();
  try {
    instance->open(node.params);
  } catch (const std::exception& e) {
    throw Error("stage '" + node.label() + "' cannot start: " + e.what());
  } catch (...) {
    throw Error("stage '" + node.label() + "' cannot start: it threw a non-standard exception");
  }
  return instance;
}

void InstancePool::prefill(int sets) {
  for (int i = 0; i < sets; ++i) {
    auto set = make_set();
    std::lock_guard lock(mutex_);
    free_.push_back(std::move(set));
  }
}

std::unique_ptr<InstancePool::Set> InstancePool::acquire() {
  {
    std::lock_guard lock(mutex_);
    if (!free_.empty()) {
      auto set = std::move(free_.back());
      free_.pop_back();
      return set;
    }
  }
  return make_set();
}

void InstancePool::release(std::unique_ptr<Set> set) {
  std::lock_guard lock(mutex_);
  free_.push_back(std::move(set));
}

std::unique_ptr<InstancePool::Set> InstancePool::make_set() const {
  auto set = std::make_unique<Set>(plan_.nodes.size());
  std::vector<std::string> errors;  // every stage that cannot open, not only the first
  for (std::size_t i = 0; i < plan_.nodes.size(); ++i) {
    const PlanNode& n = plan_.nodes[i];
    // Once-per-run stages outside maps run on an instance of their own.
    bool mine = run_once_ ? n.runs_once && n.map >= 0 : !n.runs_once;
    if (!mine || n.execution() != Execution::per_worker) continue;
    try {
      (*set)[i] = open_stage(n);
    } catch (const std::exception& e) {
      errors.emplace_back(e.what());
    }
  }
  if (!errors.empty()) throw Error(join(errors, "\n"));
  return set;
}

}  // namespace vp::engine
