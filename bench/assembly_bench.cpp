// Valid assembly states: exact enumeration of the 4x4 grid's 11,506 connected subgraphs against a
// baseline in the same run — every one of the 65,536 subsets tested by a breadth-first search —
// then the sampler's draws and the capture-recapture estimate.
#include <cstdio>

#include "bench_support.hpp"
#include "valid_states.hpp"

namespace {

using namespace vp::assembly;

AssemblyGraph grid(int rows, int cols) {
  std::vector<std::string> names;
  for (int i = 0; i < rows * cols; ++i) names.push_back("p" + std::to_string(i));
  AssemblyGraph g(names);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (c + 1 < cols) g.connect(r * cols + c, r * cols + c + 1);
      if (r + 1 < rows) g.connect(r * cols + c, (r + 1) * cols + c);
    }
  }
  return g;
}

std::int64_t brute_force(const AssemblyGraph& g) {
  std::int64_t valid = 0;
  for (std::uint32_t bits = 1; bits < (1U << g.size()); ++bits) {
    PartSet s;
    for (int p = 0; p < g.size(); ++p) {
      if ((bits >> p) & 1U) s.insert(p);
    }
    valid += g.is_valid_state(s) ? 1 : 0;
  }
  return valid;
}

}  // namespace

int main() {
  for (const auto& [rows, cols] : {std::pair{4, 4}, std::pair{4, 5}}) {
    const AssemblyGraph g = grid(rows, cols);
    std::int64_t count = 0, baseline = 0;
    const double enumerate = vp::bench::median_ms([&] {
      count = for_each_valid_state(
          g, [](const PartSet&) {}, 100'000'000);
    });
    const double brute = vp::bench::median_ms([&] { baseline = brute_force(g); });
    std::printf("%dx%d grid: %lld valid states enumerated in %.2f ms; every subset searched %.2f ms (%lld): %.0fx\n",
                rows, cols, static_cast<long long>(count), enumerate, brute, static_cast<long long>(baseline),
                brute / enumerate);
  }
  const AssemblyGraph g = grid(4, 4);
  StateSampler sampler(g, 1);
  const int draws = 10'000;
  const double sampling = vp::bench::median_ms([&] {
    for (int i = 0; i < draws; ++i) (void)sampler.next();
  });
  StateCountEstimate e;
  const double estimating = vp::bench::median_ms([&] { e = estimate_state_count(g, 4000, 11); });
  std::printf("4x4 grid: %.2f us per sample (%d proposals each); Lincoln-Petersen from 2 x 4,000 draws %.1f ms: %.0f\n",
              1000 * sampling / draws, 2 * g.size(), estimating, e.states);
}
