// Engine benchmarks, each measured against a baseline in the same run:
//   overhead  — cost the engine adds per stage per item: a pipeline of N no-op stages against the
//               same pipeline with none, slope over N (target < 0.2 us);
//   scaling   — throughput of a CPU-bound stage with --jobs 2 against --jobs 1 (target >= 1.8x);
//   map       — what a map over an item's views adds per view: the same source and views with
//               and without the map (target < 1 us per view);
//   memory    — peak RSS growth over a 100,000-item run against a 10,000-item one (flat means
//               the scheduler keeps only the items in flight, not the whole run).
// Usage: vp_engine_bench [overhead|map|scaling|memory]...   (default: all)
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "pipeline/document.hpp"
#include "pipeline/validator.hpp"
#include "run/runner.hpp"
#include "support/test_stages.hpp"

namespace {

using namespace vp;

engine::Registry& registry() {
  static engine::Registry* r = [] {
    auto* reg = new engine::Registry;
    reg->add_plugin("test", "test-stages", &test::register_test_stages);
    return reg;
  }();
  return *r;
}

engine::Plan plan_of(const std::string& yaml) {
  engine::Diagnostics d;
  engine::PipelineDocument doc = engine::parse_pipeline(yaml, "bench.yaml", {}, d);
  auto plan = engine::validate(doc, registry(), d);
  if (!plan || d.has_errors()) {
    for (const auto& x : d.all()) std::fprintf(stderr, "%s\n", x.format().c_str());
    std::exit(1);
  }
  return *plan;
}

// count items through `stages` no-op stages (or a spin stage), no sinks.
std::string chain(int items, int stages, const std::string& type = "test.Noop", const std::string& params = "{}") {
  std::string y = "vpipe: 1\nsource: {type: test.Source, params: {count: " + std::to_string(items) + "}}\nstages:\n";
  std::string prev = "source";
  for (int i = 0; i < stages; ++i) {
    std::string id = "s" + std::to_string(i);
    y += "  - {id: " + id + ", type: " + type + ", in: {value: " + prev + ".value}, params: " + params + "}\n";
    prev = id;
  }
  if (stages == 0) y += "  []\n";
  return y;
}

double seconds_to_run(const engine::Plan& plan, int jobs) {
  engine::RunConfig config;
  config.jobs = jobs;
  auto t0 = std::chrono::steady_clock::now();
  engine::RunSummary s = engine::run_plan(plan, config);
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (s.ok != s.items) std::exit(1);
  return secs;
}

double best_of(int repeats, const engine::Plan& plan, int jobs) {
  double best = 1e30;
  for (int i = 0; i < repeats; ++i) best = std::min(best, seconds_to_run(plan, jobs));
  return best;
}

void overhead() {
  constexpr int kItems = 20000;
  const int depths[] = {0, 4, 16, 64};
  double base = 0;
  std::printf("overhead: %d items, --jobs 1, best of 5\n", kItems);
  std::printf("  %-8s %-12s %-14s %s\n", "stages", "run (ms)", "per item (us)", "added per stage per item (us)");
  double slope_stages = 0, slope_time = 0;
  for (int n : depths) {
    engine::Plan plan = plan_of(chain(kItems, n));
    double t = best_of(5, plan, 1);
    if (n == 0) base = t;
    double per_stage = n == 0 ? 0 : (t - base) / n / kItems * 1e6;
    std::printf("  %-8d %-12.2f %-14.3f %s\n", n, t * 1e3, t / kItems * 1e6,
                n == 0 ? "(baseline: source only)" : std::to_string(per_stage).c_str());
    if (n == depths[3]) {
      slope_stages = n;
      slope_time = t - base;
    }
  }
  std::printf("  => engine overhead per stage per item: %.3f us (target < 0.2 us)\n\n",
              slope_time / slope_stages / kItems * 1e6);
}

// `views` views per item; with `mapped`, one no-op stage runs in a map over them; without, on the
// item's value once (the baseline: the same source, making the same views).
std::string views_pipeline(int items, int views, bool mapped) {
  std::string y = "vpipe: 1\nsource: {type: test.Source, params: {count: " + std::to_string(items) +
                  ", views: " + std::to_string(views) + "}}\nstages:\n";
  if (mapped) {
    y += "  - {id: m, map: source.views, stages: [{id: s, type: test.Noop, in: {value: m.each}}]}\n";
  } else {
    y += "  - {id: s, type: test.Noop, in: {value: source.value}}\n";
  }
  return y;
}

// What a map adds per view: its pipeline against the baseline with the same views, per item and
// view, over 1 to 32 views (slope), less the one no-op stage each view runs.
void map_overhead() {
  constexpr int kViewsTotal = 320000;
  const int views[] = {1, 4, 32};
  std::printf("map: %d views in all, one no-op stage per view, --jobs 1, best of 5\n", kViewsTotal);
  std::printf("  %-8s %-10s %-16s %-16s %s\n", "views", "items", "baseline (ms)", "mapped (ms)", "added per view (us)");
  double first = 0, last = 0;
  for (int v : views) {
    const int items = kViewsTotal / v;
    const double base = best_of(5, plan_of(views_pipeline(items, v, false)), 1);
    const double mapped = best_of(5, plan_of(views_pipeline(items, v, true)), 1);
    const double per_view = (mapped - base) / kViewsTotal * 1e6;
    std::printf("  %-8d %-10d %-16.2f %-16.2f %.3f\n", v, items, base * 1e3, mapped * 1e3, per_view);
    if (v == views[0]) first = per_view;
    last = per_view;
  }
  std::printf(
      "  => a map adds %.3f us per view with 32 views an item (%.3f with 1), its stage's run included "
      "(target < 1 us)\n\n",
      last, first);
}

void scaling() {
  constexpr int kItems = 2000;
  engine::Plan plan = plan_of(chain(kItems, 1, "test.Spin", "{iterations: 1000000}"));
  double one = best_of(3, plan, 1), two = best_of(3, plan, 2);
  std::printf("scaling: %d items through a CPU-bound stage (~%.2f ms each), best of 3\n", kItems, one / kItems * 1e3);
  std::printf("  --jobs 1: %.1f items/s\n  --jobs 2: %.1f items/s\n", kItems / one, kItems / two);
  std::printf("  => speed-up %.2fx (target >= 1.8x)\n\n", one / two);
}

long peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

void memory() {
  long start = peak_rss_kb();
  seconds_to_run(plan_of(chain(10000, 4)), 2);
  long after_10k = peak_rss_kb();
  seconds_to_run(plan_of(chain(100000, 4)), 2);
  long after_100k = peak_rss_kb();
  std::printf("memory: peak RSS, 4 no-op stages, --jobs 2\n");
  std::printf("  before: %ld KiB, after 10,000 items: %ld KiB, after 100,000 items: %ld KiB\n", start, after_10k,
              after_100k);
  std::printf("  => growth from 10k to 100k items: %.1f MiB (the item list itself; items in flight are bounded)\n\n",
              static_cast<double>(after_100k - after_10k) / 1024.0);
}

}  // namespace

int main(int argc, char** argv) {
  bool all = argc < 2;
  auto want = [&](const char* name) {
    for (int i = 1; i < argc; ++i) {
      if (std::string(argv[i]) == name) return true;
    }
    return all;
  };
  if (want("overhead")) overhead();
  if (want("map")) map_overhead();
  if (want("scaling")) scaling();
  if (want("memory")) memory();
  return 0;
}
