#pragma once
// Per-worker stage instances. An item (or a view of one, in a map) checks a set out for each
// parallel step, so that no two items ever share an instance, even when a thread waiting inside a
// stage's own parallel loop picks up another item.
#include <memory>
#include <mutex>
#include <vector>
#include <vp/stage.hpp>

#include "pipeline/plan.hpp"

namespace vp::engine {

// `stage` opened with its parameters; throws vp::Error naming the stage if it cannot start.
std::unique_ptr<Stage> open_stage(const PlanNode& node);

class InstancePool {
 public:
  using Set = std::vector<std::unique_ptr<Stage>>;  // by node index; null for other nodes

  // A pool of the per-worker stages that run once per item, or (`run_once`) of those that run
  // once per run in a map.
  InstancePool(const Plan& plan, bool run_once) : plan_(plan), run_once_(run_once) {}

  // Opens `sets` sets now, so that a stage that cannot open stops the run before any item.
  void prefill(int sets);
  std::unique_ptr<Set> acquire();
  void release(std::unique_ptr<Set> set);

  // A set checked out for as long as it lives, returned to the pool whatever happens.
  class Lease {
   public:
    explicit Lease(InstancePool& pool) : pool_(pool), set_(pool.acquire()) {}
    ~Lease() { pool_.release(std::move(set_)); }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    Stage& operator[](std::size_t node) const { return *(*set_)[node]; }

   private:
    InstancePool& pool_;
    std::unique_ptr<Set> set_;
  };

 private:
  std::unique_ptr<Set> make_set() const;

  const Plan& plan_;
  bool run_once_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<Set>> free_;
};

}  // namespace vp::engine
