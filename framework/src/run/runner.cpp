#include "run/runner.hpp"

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <unordered_set>

#include "run/item_state.hpp"
#include "run/log.hpp"
#include "run/trace.hpp"

namespace vp::engine {

namespace {

using Clock = std::chrono::steady_clock;

// A maximal run of consecutive nodes (in topological order) that share a scheduling mode: one TBB
// filter each, parallel for per-worker stages, serial in input order for serial ones.
struct Segment {
  bool serial = false;
  std::vector<std::size_t> nodes;
};

std::vector<Segment> segments_of(const Plan& plan) {
  std::vector<Segment> out;
  for (std::size_t i = 0; i < plan.nodes.size(); ++i) {
    Execution e = plan.nodes[i].execution();
    if (e == Execution::once_per_run) continue;
    bool serial = e == Execution::serial;
    // A serial stage gets a filter of its own, so that only it waits for input order.
    if (out.empty() || serial || out.back().serial) out.push_back({serial, {}});
    out.back().nodes.push_back(i);
  }
  return out;
}

template <class T>
T opened(const PlanNode& node, T instance) {
  try {
    instance->open(node.params);
  } catch (const std::exception& e) {
    throw Error("stage '" + node.label() + "' cannot start: " + e.what());
  } catch (...) {
    throw Error("stage '" + node.label() + "' cannot start: it threw a non-standard exception");
  }
  return instance;
}

std::unique_ptr<Stage> make_stage(const PlanNode& node) {
  if (node.role == NodeRole::source) return node.entry->make_source();
  return node.entry->make_stage();
}

// Per-worker stage instances. An item checks a set out for each parallel segment, so that no two
// items ever share an instance, even when a thread waiting inside a stage's own parallel loop
// picks up another item. One set per worker is opened before the run, so that a stage that cannot
// open stops the run before any item; more are only made for such re-entrant items.
class InstancePool {
 public:
  using Set = std::vector<std::unique_ptr<Stage>>;  // by node index; null for other nodes

  explicit InstancePool(const Plan& plan) : plan_(plan) {}

  void prefill(int sets) {
    for (int i = 0; i < sets; ++i) free_.push_back(make_set());
  }

  std::unique_ptr<Set> acquire() {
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

  void release(std::unique_ptr<Set> set) {
    std::lock_guard lock(mutex_);
    free_.push_back(std::move(set));
  }

 private:
  std::unique_ptr<Set> make_set() const {
    auto set = std::make_unique<Set>(plan_.nodes.size());
    for (std::size_t i = 0; i < plan_.nodes.size(); ++i) {
      const PlanNode& n = plan_.nodes[i];
      if (n.execution() == Execution::per_worker) (*set)[i] = opened(n, make_stage(n));
    }
    return set;
  }

  const Plan& plan_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<Set>> free_;
};

struct OpenSink {
  const PlanNode* node;
  std::unique_ptr<Sink> sink;
  bool keeps_records;  // what --resume trusts: written after every other sink has succeeded
};

class Runner {
 public:
  Runner(const Plan& plan, const RunConfig& config)
      : plan_(plan),
        config_(config),
        jobs_(config.jobs > 0 ? config.jobs : tbb::info::default_concurrency()),
        pool_(plan),
        start_(Clock::now()) {}

  RunSummary run() {
    // Caps every TBB thread in the process, including those of stages' own parallel loops (and
    // OpenCV's), for the whole run, once-per-run stages included.
    tbb::global_control cap(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(jobs_));
    tbb::task_arena arena(jobs_);
    make_tap_folders(config_.taps);
    arena.execute([&] {
      run_once_per_run_stages();
      open_stages();
      list_items();
      open_sinks();
      if (!config_.trace_path.empty()) trace_.emplace(config_.trace_path);
      progress_.emplace(config_.progress, items_.size());
      std::size_t tokens = config_.max_in_flight > 0 ? config_.max_in_flight : static_cast<std::size_t>(4 * jobs_);
      tbb::parallel_pipeline(tokens, build_filters());
    });
    progress_->finish();

    std::size_t handled = summary_.ok + summary_.failed + summary_.resumed;
    summary_.interrupted = config_.stop != nullptr && config_.stop->load() && handled < items_.size();
    summary_.stopped_early = !summary_.interrupted && handled < items_.size();
    finish_outputs();
    if (fatal_) throw Error(*fatal_);
    summary_.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    return summary_;
  }

 private:
  void run_once_per_run_stages() {
    ItemState run_item;
    run_item.spec.key = "(run)";
    run_item.values.resize(plan_.slot_types.size());
    for (std::size_t i = 0; i < plan_.nodes.size(); ++i) {
      const PlanNode& n = plan_.nodes[i];
      if (n.execution() != Execution::once_per_run) continue;
      auto stage = opened(n, n.entry->make_stage());
      run_node(i, *stage, run_item);
      if (run_item.status == ItemStatus::failed) throw Error("stage '" + n.label() + "' failed: " + run_item.error);
    }
    for (const std::string& w : run_item.warnings) log_warning(w);
    shared_values_ = std::move(run_item.values);
  }

  void open_stages() {
    for (std::size_t i = 0; i < plan_.nodes.size(); ++i) {
      if (plan_.nodes[i].execution() == Execution::serial)
        serial_[i] = opened(plan_.nodes[i], make_stage(plan_.nodes[i]));
    }
    pool_.prefill(jobs_);
  }

  // The source instance that will also load the items lists them.
  void list_items() {
    const PlanNode& src = plan_.nodes.front();
    std::unique_ptr<InstancePool::Set> set;
    Stage* source = serial_.count(0) ? serial_.at(0).get() : nullptr;
    if (source == nullptr) {
      set = pool_.acquire();
      source = (*set)[0].get();
    }
    try {
      items_ = static_cast<Source&>(*source).enumerate();
    } catch (const std::exception& e) {
      throw Error("source '" + src.label() + "': " + e.what());
    }
    if (set) pool_.release(std::move(set));
    std::unordered_set<std::string> keys;
    for (const ItemSpec& item : items_) {
      if (!keys.insert(item.key).second)
        throw Error("source '" + src.label() + "' listed item '" + item.key + "' twice");
    }
    summary_.items = items_.size();
  }

  void open_sinks() {
    RunOptions options{config_.resume};
    std::optional<std::set<std::string>> done;
    for (const PlanNode& n : plan_.sinks) {
      std::unique_ptr<Sink> sink = n.entry->make_sink();
      std::vector<std::string> keys;
      bool keeps_records = false;
      try {
        sink->open(n.params, options);
        keeps_records = sink->completed_items(keys);
      } catch (const std::exception& e) {
        throw Error("sink '" + n.label() + "' cannot start: " + e.what());
      }
      if (keeps_records && config_.resume) {
        std::set<std::string> mine(keys.begin(), keys.end());
        if (done) {
          std::set<std::string> both;
          for (const std::string& k : *done) {
            if (mine.count(k)) both.insert(k);
          }
          done = std::move(both);
        } else {
          done = std::move(mine);
        }
      }
      sinks_.push_back({&n, std::move(sink), keeps_records});
    }
    std::stable_partition(sinks_.begin(), sinks_.end(), [](const OpenSink& s) { return !s.keeps_records; });
    if (config_.resume && !done)
      log_warning("--resume: no sink of this pipeline keeps per-item results, so every item runs");
    if (done) {
      done_.insert(done->begin(), done->end());
      std::size_t skip = 0;
      for (const ItemSpec& item : items_) skip += done_.count(item.key);
      log_info("resuming: " + std::to_string(skip) + " of " + std::to_string(items_.size()) +
               " items are already done");
    }
  }

  tbb::filter<void, void> build_filters() {
    auto head = tbb::make_filter<void, ItemState*>(tbb::filter_mode::serial_in_order,
                                                   [this](tbb::flow_control& fc) { return next_item(fc); });
    for (const Segment& seg : segments_of(plan_)) {
      auto mode = seg.serial ? tbb::filter_mode::serial_in_order : tbb::filter_mode::parallel;
      head = head & tbb::make_filter<ItemState*, ItemState*>(mode, [this, seg](ItemState* item) {
               run_segment(seg, *item);
               return item;
             });
    }
    return head & tbb::make_filter<ItemState*, void>(tbb::filter_mode::serial_in_order,
                                                     [this](ItemState* item) { finish_item(item); });
  }

  ItemState* next_item(tbb::flow_control& fc) {
    bool stop = (config_.stop != nullptr && config_.stop->load()) || halted_.load();
    if (stop || next_ >= items_.size()) {
      fc.stop();
      return nullptr;
    }
    auto* item = new ItemState;
    item->index = next_;
    item->spec = items_[next_++];
    item->values = shared_values_;
    if (done_.count(item->spec.key)) item->status = ItemStatus::resumed;
    return item;
  }

  void run_segment(const Segment& seg, ItemState& item) {
    if (item.status != ItemStatus::ok) return;
    if (seg.serial) {
      for (std::size_t i : seg.nodes) run_node(i, *serial_.at(i), item);
      return;
    }
    std::unique_ptr<InstancePool::Set> set;
    try {
      set = pool_.acquire();
    } catch (const std::exception& e) {
      fail(item, plan_.nodes[seg.nodes.front()], e.what());
      return;
    }
    for (std::size_t i : seg.nodes) run_node(i, *(*set)[i], item);
    pool_.release(std::move(set));
  }

  void run_node(std::size_t index, Stage& stage, ItemState& item) {
    if (item.status != ItemStatus::ok) return;
    const PlanNode& node = plan_.nodes[index];
    NodeContext ctx(node, item, plan_.slot_types);
    Clock::time_point t0 = Clock::now();
    try {
      stage.process(ctx);
      for (const PortBinding& out : node.outputs) {
        if (item.values[static_cast<std::size_t>(out.slot)].empty()) {
          throw Error("stage finished without producing its output '" + out.port + "'");
        }
      }
    } catch (const std::exception& e) {
      fail(item, node, e.what());
    } catch (...) {
      fail(item, node, "stage threw a non-standard exception");
    }
    Clock::time_point t1 = Clock::now();
    item.timings.push_back({node.id, std::chrono::duration<double, std::milli>(t1 - t0).count()});
    if (trace_) {
      auto us = [&](Clock::time_point t) {
        return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(t - start_).count());
      };
      item.trace.push_back({node.id, us(t0), us(t1) - us(t0), trace_thread_id()});
    }
    // After the clock stops: drawing and writing taps is not the stage's time.
    if (item.status == ItemStatus::ok) write_taps(config_.taps, index, item);
  }

  void fail(ItemState& item, const PlanNode& node, std::string message) {
    item.fail(node, std::move(message));
    if (config_.fail_fast) halted_ = true;
  }

  // The output filter: never lets an exception escape into TBB.
  void finish_item(ItemState* raw) {
    std::unique_ptr<ItemState> item(raw);
    if (fatal_ || (config_.fail_fast && first_failure_ && item->index > *first_failure_)) return;
    try {
      deliver(*item);
    } catch (const std::exception& e) {
      fatal_ = e.what();
    } catch (...) {
      fatal_ = "a sink threw a non-standard exception on item '" + item->spec.key + "'";
    }
    if (fatal_) halted_ = true;
  }

  void deliver(ItemState& item) {
    for (OpenSink& s : sinks_) {
      ItemReport report{item.spec, item.status, item.failed_stage, item.error, item.warnings, item.timings};
      NodeContext ctx(*s.node, item, plan_.slot_types);
      try {
        s.sink->write(ctx, report);
      } catch (const std::exception& e) {
        // A sink that keeps the records --resume trusts cannot go on; any other sink's failure is
        // this item's failure, which the record-keeping sinks (written last) then record.
        if (s.keeps_records)
          throw Error("sink '" + s.node->label() + "' failed on item '" + item.spec.key + "': " + e.what());
        if (item.status != ItemStatus::failed) fail(item, *s.node, e.what());
      }
    }
    switch (item.status) {
      case ItemStatus::ok: ++summary_.ok; break;
      case ItemStatus::resumed: ++summary_.resumed; break;
      case ItemStatus::failed:
        ++summary_.failed;
        if (!first_failure_) first_failure_ = item.index;
        log_error("item '" + item.spec.key + "': stage '" + item.failed_stage + "': " + item.error);
        break;
    }
    for (const std::string& w : item.warnings) log_warning("item '" + item.spec.key + "': " + w);
    if (trace_) trace_->add(item.spec.key, item.trace);
    progress_->update(summary_.ok + summary_.failed + summary_.resumed, summary_.failed);
  }

  void finish_outputs() {
    bool complete = summary_.complete() && !fatal_;
    for (OpenSink& s : sinks_) {
      try {
        s.sink->close(complete);
      } catch (const std::exception& e) {
        if (!fatal_) fatal_ = "sink '" + s.node->label() + "' failed to finish: " + e.what();
      }
    }
    if (trace_) trace_->finish();
  }

  const Plan& plan_;
  const RunConfig& config_;
  int jobs_;
  InstancePool pool_;
  Clock::time_point start_;
  std::map<std::size_t, std::unique_ptr<Stage>> serial_;
  std::vector<Payload> shared_values_;  // outputs of once-per-run stages, in their slots
  std::vector<ItemSpec> items_;
  std::size_t next_ = 0;
  std::unordered_set<std::string> done_;
  std::vector<OpenSink> sinks_;
  std::optional<TraceWriter> trace_;
  std::optional<Progress> progress_;
  std::atomic<bool> halted_{false};
  std::optional<std::size_t> first_failure_;
  std::optional<std::string> fatal_;
  RunSummary summary_;
};

}  // namespace

RunSummary run_plan(const Plan& plan, const RunConfig& config) {
  if (plan.nodes.empty() || plan.nodes.front().role != NodeRole::source) throw Error("the plan has no source");
  return Runner(plan, config).run();
}

}  // namespace vp::engine
