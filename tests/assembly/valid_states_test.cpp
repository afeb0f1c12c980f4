// Valid assembly states against brute force: every connected subgraph once, uniform samples, and
// the capture-recapture count.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <unordered_map>
#include <unordered_set>
#include <valid_states.hpp>
#include <vp/error.hpp>

namespace vp::assembly {
namespace {

AssemblyGraph unnamed(int parts) {
  std::vector<std::string> names;
  for (int i = 0; i < parts; ++i) names.push_back("p" + std::to_string(i));
  return AssemblyGraph(names);
}

AssemblyGraph path(int n) {
  AssemblyGraph g = unnamed(n);
  for (int i = 0; i + 1 < n; ++i) g.connect(i, i + 1);
  return g;
}

AssemblyGraph cycle(int n) {
  AssemblyGraph g = path(n);
  g.connect(n - 1, 0);
  return g;
}

AssemblyGraph grid(int rows, int cols) {
  AssemblyGraph g = unnamed(rows * cols);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (c + 1 < cols) g.connect(r * cols + c, r * cols + c + 1);
      if (r + 1 < rows) g.connect(r * cols + c, (r + 1) * cols + c);
    }
  }
  return g;
}

// Every subset of the parts, kept when a breadth-first search from one part reaches all of it.
std::unordered_set<PartSet, PartSetHash> brute_force(const AssemblyGraph& g) {
  std::unordered_set<PartSet, PartSetHash> valid;
  for (std::uint32_t bits = 1; bits < (1U << g.size()); ++bits) {
    std::vector<int> members;
    for (int p = 0; p < g.size(); ++p) {
      if ((bits >> p) & 1U) members.push_back(p);
    }
    std::vector<int> queue{members[0]};
    std::uint32_t reached = 1U << members[0];
    for (std::size_t i = 0; i < queue.size(); ++i) {
      g.neighbours(queue[i]).for_each([&](int q) {
        if (((bits >> q) & 1U) && !((reached >> q) & 1U)) {
          reached |= 1U << q;
          queue.push_back(q);
        }
      });
    }
    if (reached != bits) continue;
    PartSet s;
    for (int p : members) s.insert(p);
    valid.insert(s);
  }
  return valid;
}

void expect_enumeration_is_brute_force(const AssemblyGraph& g, std::int64_t expected) {
  const auto truth = brute_force(g);
  std::unordered_set<PartSet, PartSetHash> seen;
  std::int64_t repeats = 0, invalid = 0;
  const std::int64_t n = for_each_valid_state(
      g,
      [&](const PartSet& s) {
        repeats += seen.insert(s).second ? 0 : 1;
        invalid += truth.count(s) ? 0 : 1;
      },
      1'000'000);
  EXPECT_EQ(static_cast<std::int64_t>(truth.size()), expected);
  EXPECT_EQ(n, expected);
  EXPECT_EQ(repeats, 0);
  EXPECT_EQ(invalid, 0);
  EXPECT_EQ(seen.size(), truth.size());
}

TEST(ValidStates, EnumerationIsBruteForceOnAPathACycleAndAGrid) {
  expect_enumeration_is_brute_force(path(7), 7 * 8 / 2);   // the runs of a path
  expect_enumeration_is_brute_force(cycle(7), 7 * 6 + 1);  // the arcs of a cycle, and all of it
  expect_enumeration_is_brute_force(grid(4, 4), 11506);    // the count the issue quotes
  AssemblyGraph star = unnamed(6);                         // a hub and five spokes
  for (int i = 1; i < 6; ++i) star.connect(0, i);
  expect_enumeration_is_brute_force(star, (1 << 5) + 5);  // the hub with any spokes, or a spoke
}

TEST(ValidStates, APartWithoutContactsIsAStateAlone) {
  AssemblyGraph loose({"a", "b", "c", "d"});
  loose.connect(0, 1);
  loose.connect(1, 2);
  expect_enumeration_is_brute_force(loose, 6 + 1);
  PartSet split;
  split.insert(0);
  split.insert(3);
  EXPECT_FALSE(loose.is_valid_state(split));
  EXPECT_FALSE(loose.is_valid_state(PartSet{}));
  EXPECT_EQ(describe(loose, split), "{a, d}");
  // The sampler's chain could not leave the piece it starts in: refused, not biased.
  EXPECT_THROW(StateSampler(loose, 1), Error);
  EXPECT_THROW(estimate_state_count(loose, 100, 1), Error);
}

TEST(ValidStates, TooManyToEnumerateIsAnError) {
  EXPECT_THROW(for_each_valid_state(
                   grid(4, 4), [](const PartSet&) {}, 10'000),
               Error);
}

TEST(ValidStates, BadGraphsAreErrors) {
  EXPECT_THROW(AssemblyGraph({}), Error);
  EXPECT_THROW(AssemblyGraph({"a", "a"}), Error);
  EXPECT_THROW(AssemblyGraph(std::vector<std::string>(PartSet::kCapacity + 1, "x")), Error);
  AssemblyGraph g({"a", "b"});
  EXPECT_THROW(g.connect(0, 0), Error);
  EXPECT_THROW(g.connect(0, 2), Error);
}

// Pearson's chi-square of the sampler's counts over a 2 x 3 grid's valid states against uniform,
// below the 0.1 % critical value (Wilson–Hilferty): a sampler biased towards small or large states
// (one that proposed additions and removals unevenly) is far above it.
TEST(ValidStates, SamplerIsUniform) {
  const AssemblyGraph g = grid(2, 3);
  std::vector<PartSet> states;
  for_each_valid_state(
      g, [&](const PartSet& s) { states.push_back(s); }, 1000);
  std::unordered_map<PartSet, int, PartSetHash> counts;
  for (const PartSet& s : states) counts[s] = 0;
  StateSampler sampler(g, 7);
  const int draws = 40'000;
  for (int i = 0; i < draws; ++i) ++counts.at(sampler.next());
  const double expected = static_cast<double>(draws) / static_cast<double>(states.size());
  double chi2 = 0;
  for (const auto& [s, n] : counts) chi2 += (n - expected) * (n - expected) / expected;
  const double dof = static_cast<double>(states.size()) - 1, z = 3.09;
  const double critical = dof * std::pow(1 - 2 / (9 * dof) + z * std::sqrt(2 / (9 * dof)), 3);
  std::printf("chi-square %.1f over %zu states (0.1 %% critical value %.1f)\n", chi2, states.size(), critical);
  EXPECT_LT(chi2, critical) << states.size() << " states, " << draws << " draws";
  EXPECT_GT(sampler.acceptance(), 0.2);
}

TEST(ValidStates, CaptureRecaptureIsWithinTenPercentOnTheGrid) {
  const StateCountEstimate e = estimate_state_count(grid(4, 4), 4000, 11);
  std::printf("%.0f states (95 %% interval %.0f..%.0f) from %lld and %lld distinct, %lld in both\n", e.states, e.low,
              e.high, static_cast<long long>(e.first), static_cast<long long>(e.second),
              static_cast<long long>(e.both));
  EXPECT_NEAR(e.states, 11506, 0.1 * 11506) << e.first << " and " << e.second << " distinct, " << e.both << " in both";
  EXPECT_LE(e.low, 11506);
  EXPECT_GE(e.high, 11506);
}

}  // namespace
}  // namespace vp::assembly
