#pragma once
// The valid states of an assembly (its non-empty connected subgraphs): every one exactly once for
// a small graph, uniform samples for a large one, and the capture-recapture estimate of how many
// there are (the paper counts two million for its engine this way).
#include <cstdint>
#include <functional>
#include <optional>
#include <random>

#include "assembly_graph.hpp"

namespace vp::assembly {

// Calls visit(state) once for every valid state and returns how many there are. Throws vp::Error
// once more than `limit` are found: the count grows exponentially with the parts.
std::int64_t for_each_valid_state(const AssemblyGraph& graph, const std::function<void(const PartSet&)>& visit,
                                  std::int64_t limit);
// The same, but stops once more than `limit` are found and returns nothing: the caller then
// knows that they are too many, having visited some of them.
std::optional<std::int64_t> for_each_valid_state_within(const AssemblyGraph& graph,
                                                        const std::function<void(const PartSet&)>& visit,
                                                        std::int64_t limit);

// Valid states drawn uniformly: a Metropolis chain that toggles one part chosen uniformly and
// keeps the result when it is still valid. The proposal is symmetric and the chain irreducible
// (any state reaches any other by removing leaves and adding neighbours), so its stationary
// distribution is uniform over the valid states.
class StateSampler {
 public:
  // `steps_per_sample` proposals between two samples (0: twice the parts), after a burn-in of a
  // hundred samples' worth. Throws vp::Error when the graph is not connected (the chain could not
  // leave the piece it starts in).
  StateSampler(const AssemblyGraph& graph, std::uint64_t seed, int steps_per_sample = 0);

  const PartSet& next();
  // The fraction of proposals kept so far.
  [[nodiscard]] double acceptance() const;

 private:
  void step();

  const AssemblyGraph& graph_;
  std::mt19937_64 rng_;
  std::uniform_int_distribution<int> pick_;
  int steps_per_sample_;
  PartSet state_;
  std::int64_t proposed_ = 0, accepted_ = 0;
};

// Lincoln–Petersen (Chapman's form): two independent captures of `draws` samples each; with M and
// C distinct states in them and R in both, N ≈ (M+1)(C+1)/(R+1) − 1.
struct StateCountEstimate {
  double states = 0;         // the estimate
  double low = 0, high = 0;  // its 95 % interval (normal approximation)
  std::int64_t first = 0, second = 0, both = 0;
};
StateCountEstimate estimate_state_count(const AssemblyGraph& graph, int draws, std::uint64_t seed);

}  // namespace vp::assembly
