#pragma once
// What every benchmark here needs: where the real data is, and a median timing of a call.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <vector>

namespace vp::bench {

// VP_DATA_DIR, else ../shared/data beside the checkout (as configured).
inline std::filesystem::path data_dir() {
  const char* env = std::getenv("VP_DATA_DIR");
  return env ? std::filesystem::path(env) : std::filesystem::path(VP_BENCH_DATA_DIR);
}

// Median wall time of one call in milliseconds, over enough repetitions to fill about
// `budget_ms` (at least 3, at most 2000), after a warm-up call.
inline double median_ms(const std::function<void()>& work, double budget_ms = 300) {
  using clock = std::chrono::steady_clock;
  work();
  auto start = clock::now();
  work();
  const double once = std::chrono::duration<double, std::milli>(clock::now() - start).count();
  const int repeats = std::clamp(static_cast<int>(budget_ms / std::max(once, 1e-3)), 3, 2000);
  std::vector<double> times(static_cast<std::size_t>(repeats));
  for (double& t : times) {
    start = clock::now();
    work();
    t = std::chrono::duration<double, std::milli>(clock::now() - start).count();
  }
  std::nth_element(times.begin(), times.begin() + repeats / 2, times.end());
  return times[static_cast<std::size_t>(repeats / 2)];
}

}  // namespace vp::bench
