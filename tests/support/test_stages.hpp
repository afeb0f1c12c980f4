#pragma once
// Stages for the engine's tests and benchmarks: deterministic values, controllable delays,
// failures and crashes, and counters that let a test see how the scheduler used them.
#include <atomic>
#include <mutex>
#include <string>
#include <vector>
#include <vp/vp.hpp>

namespace vp::test {

void register_test_stages(Registrar& r);

// What the in-process test sink test.Collect received, in the order it received it.
struct Collected {
  std::string key;
  ItemStatus status;
  std::string error;
  double value;                                       // the "value" input's "v", or NaN when absent
  std::vector<std::pair<std::string, double>> views;  // the "views" input's (view, v), in order
};

struct Counters {
  std::atomic<int> instances{0};            // test.Add instances created
  std::atomic<int> once_runs{0};            // test.Once process() calls
  std::atomic<int> count_runs{0};           // test.Count process() calls
  std::atomic<int> serial_order_errors{0};  // test.Serial items seen out of input order
  std::atomic<int> concurrent_use{0};       // times a test.Add instance was entered by two items at once
  std::atomic<int> closed{-1};              // test.Collect's close(): -1 not called, else `complete`
  std::atomic<int> live_items{0};           // items between test.Source and test.Collect
  std::atomic<int> max_live_items{0};
  std::atomic<int> pool_reuses{0};         // test.PooledFill buffers taken back from its pool
  std::atomic<int> max_pool_size{0};       // the most buffers a test.PooledFill pool held
  std::atomic<int> changed_while_held{0};  // buffers test.KeepBuffers saw refilled while it held them
  std::mutex mutex;
  std::vector<Collected> collected;
  std::vector<std::string> views_seen;  // "<item>/<view>" for each test.Count call

  void reset();
};
Counters& counters();

}  // namespace vp::test
