#include "valid_states.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>
#include <vp/error.hpp>

namespace vp::assembly {

namespace {

// Wernicke's ESU without a size limit: the connected sets whose lowest part is `root`, each
// grown only by parts above the root that neither are in it nor touch it (its exclusive
// neighbours), so that each set is reached by one path of the recursion.
class Enumeration {
 public:
  Enumeration(const AssemblyGraph& g, const std::function<void(const PartSet&)>& visit, std::int64_t limit)
      : g_(g), visit_(visit), limit_(limit) {}

  // False once more than the limit are found.
  bool from(int root) {
    above_ = PartSet{};
    for (int p = root + 1; p < g_.size(); ++p) above_.insert(p);
    PartSet state;
    state.insert(root);
    extend(state, g_.neighbours(root) & above_, g_.neighbours(root));
    return count_ <= limit_;
  }
  [[nodiscard]] std::int64_t count() const { return count_; }

 private:
  void extend(const PartSet& state, PartSet extension, const PartSet& touching) {
    if (++count_ > limit_) return;
    visit_(state);
    while (!extension.empty() && count_ <= limit_) {
      const int w = extension.first();
      extension.erase(w);
      PartSet grown = state;
      grown.insert(w);
      const PartSet exclusive = (g_.neighbours(w) - state - touching) & above_;
      extend(grown, extension | exclusive, touching | g_.neighbours(w));
    }
  }

  const AssemblyGraph& g_;
  const std::function<void(const PartSet&)>& visit_;
  std::int64_t limit_, count_ = 0;
  PartSet above_;
};

}  // namespace

std::optional<std::int64_t> for_each_valid_state_within(const AssemblyGraph& graph,
                                                        const std::function<void(const PartSet&)>& visit,
                                                        std::int64_t limit) {
  Enumeration e(graph, visit, limit);
  for (int root = 0; root < graph.size(); ++root) {
    if (!e.from(root)) return std::nullopt;
  }
  return e.count();
}

std::int64_t for_each_valid_state(const AssemblyGraph& graph, const std::function<void(const PartSet&)>& visit,
                                  std::int64_t limit) {
  if (const auto n = for_each_valid_state_within(graph, visit, limit)) return *n;
  throw Error("the assembly has more than " + std::to_string(limit) +
              " valid states: too many to enumerate (sample them instead)");
}

StateSampler::StateSampler(const AssemblyGraph& graph, std::uint64_t seed, int steps_per_sample)
    : graph_(graph),
      rng_(seed),
      pick_(0, graph.size() - 1),
      steps_per_sample_(steps_per_sample > 0 ? steps_per_sample : 2 * graph.size()) {
  if (!graph.is_valid_state(graph.all())) {
    throw Error(
        "the assembly's contact graph is not connected: a chain of one-part toggles stays in the piece it "
        "starts in, so its samples would not be uniform over the valid states");
  }
  state_.insert(pick_(rng_));
  for (int i = 0; i < 100 * steps_per_sample_; ++i) step();
}

void StateSampler::step() {
  const int part = pick_(rng_);
  ++proposed_;
  if (!state_.contains(part)) {
    // Adding a part keeps the state connected exactly when the part touches it.
    if ((graph_.neighbours(part) & state_).empty()) return;
    state_.insert(part);
  } else {
    PartSet smaller = state_;
    smaller.erase(part);
    if (!graph_.is_valid_state(smaller)) return;
    state_ = smaller;
  }
  ++accepted_;
}

const PartSet& StateSampler::next() {
  for (int i = 0; i < steps_per_sample_; ++i) step();
  return state_;
}

double StateSampler::acceptance() const {
  return proposed_ == 0 ? 0.0 : static_cast<double>(accepted_) / static_cast<double>(proposed_);
}

StateCountEstimate estimate_state_count(const AssemblyGraph& graph, int draws, std::uint64_t seed) {
  if (draws < 1) throw Error("a capture needs at least one draw; got " + std::to_string(draws));
  auto capture = [&](std::uint64_t s) {
    StateSampler sampler(graph, s);
    std::unordered_set<PartSet, PartSetHash> seen;
    for (int i = 0; i < draws; ++i) seen.insert(sampler.next());
    return seen;
  };
  const auto first = capture(seed), second = capture(seed ^ 0xA5A5A5A5DEADBEEFULL);
  StateCountEstimate e;
  e.first = static_cast<std::int64_t>(first.size());
  e.second = static_cast<std::int64_t>(second.size());
  for (const PartSet& s : second) e.both += first.count(s) ? 1 : 0;
  const double m = static_cast<double>(e.first), c = static_cast<double>(e.second), r = static_cast<double>(e.both);
  e.states = (m + 1) * (c + 1) / (r + 1) - 1;
  const double variance = (m + 1) * (c + 1) * (m - r) * (c - r) / ((r + 1) * (r + 1) * (r + 2));
  const double half = 1.96 * std::sqrt(variance);
  e.low = std::max(e.states - half, m + c - r);  // at least the states seen
  e.high = e.states + half;
  return e;
}

}  // namespace vp::assembly
