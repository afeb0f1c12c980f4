#include "state_estimate.hpp"

#include <algorithm>
#include <vp/error.hpp>

#include "valid_states.hpp"

namespace vp::assembly {

namespace {

double objective_of(const PartSet& s, const std::vector<double>& gain) {
  double sum = 0;
  s.for_each([&](int p) { sum += gain[static_cast<std::size_t>(p)]; });
  return sum;
}

// The connected pieces of `parts` (as the graph joins them).
std::vector<PartSet> pieces(const AssemblyGraph& g, PartSet parts) {
  std::vector<PartSet> out;
  while (!parts.empty()) {
    PartSet piece, frontier;
    frontier.insert(parts.first());
    while (!frontier.empty()) {
      piece |= frontier;
      PartSet next;
      frontier.for_each([&](int p) { next |= g.neighbours(p); });
      frontier = (next & parts) - piece;
    }
    out.push_back(piece);
    parts -= piece;
  }
  return out;
}

StateChoice greedy(const AssemblyGraph& g, const std::vector<double>& gain) {
  PartSet above;
  for (int p = 0; p < g.size(); ++p) {
    if (gain[static_cast<std::size_t>(p)] > 0) above.insert(p);
  }
  StateChoice best;
  best.exact = false;
  best.objective = -1e300;
  if (above.empty()) {  // a state is not empty: the least-bad part alone
    const auto top = std::max_element(gain.begin(), gain.end()) - gain.begin();
    best.state.insert(static_cast<int>(top));
  } else {
    for (const PartSet& piece : pieces(g, above)) {
      if (const double o = objective_of(piece, gain); o > best.objective) {
        best.state = piece;
        best.objective = o;
      }
    }
  }
  best.objective = objective_of(best.state, gain);
  // Single-part toggles that keep the state valid and raise the objective, until none does.
  for (bool improved = true; improved;) {
    improved = false;
    for (int p = 0; p < g.size(); ++p) {
      PartSet moved = best.state;
      moved.toggle(p);
      ++best.compared;
      const double o = objective_of(moved, gain);
      if (o > best.objective + 1e-12 && g.is_valid_state(moved)) {
        best.state = moved;
        best.objective = o;
        improved = true;
      }
    }
  }
  return best;
}

}  // namespace

std::vector<PartEvidence> part_evidence(const VoxelGrid& grid, const std::vector<std::vector<std::uint32_t>>& voxels,
                                        const EvidenceRule& rule) {
  std::vector<std::uint8_t> owners(grid.count(), 0);  // how many parts claim each voxel, saturating
  for (const auto& part : voxels) {
    for (std::uint32_t v : part) {
      if (v >= owners.size()) throw Error("a part's voxel lies outside the evidence grid");
      owners[v] = static_cast<std::uint8_t>(std::min(owners[v] + 1, 2));
    }
  }
  std::vector<PartEvidence> out;
  for (const auto& part : voxels) {
    PartEvidence e;
    double sum = 0;
    for (const bool shared_too : {false, true}) {
      for (std::uint32_t v : part) {
        if (!shared_too && owners[v] > 1) continue;
        ++e.voxels;
        if (grid.seen[v] == 0) continue;
        ++e.seen;
        if (rule.evidence == Evidence::mean) {
          sum += grid.value(v);
        } else {  // the views the voxel falls outside of, from the mean of binary silhouettes
          sum += (1 - grid.value(v)) * grid.seen[v] <= rule.misses + 0.5 ? 1 : 0;
        }
      }
      if (e.voxels > 0) break;  // the part's own voxels; the shared ones only when it has none
    }
    e.score = e.seen > 0 ? sum / e.seen : 0.0;
    out.push_back(e);
  }
  return out;
}

StateChoice best_valid_state(const AssemblyGraph& g, const std::vector<double>& scores, double threshold,
                             std::int64_t exact_limit) {
  if (scores.size() != static_cast<std::size_t>(g.size())) {
    throw Error("an assembly of " + std::to_string(g.size()) + " parts needs as many scores; got " +
                std::to_string(scores.size()));
  }
  std::vector<double> gain(scores.size());
  for (std::size_t p = 0; p < scores.size(); ++p) gain[p] = scores[p] - threshold;
  StateChoice best;
  best.objective = -1e300;
  const auto compared = for_each_valid_state_within(
      g,
      [&](const PartSet& s) {
        if (const double o = objective_of(s, gain); o > best.objective) {
          best.objective = o;
          best.state = s;
        }
      },
      exact_limit);
  if (!compared) return greedy(g, gain);  // too many states to compare them all
  best.compared = *compared;
  return best;
}

double assembly_accuracy(const PartSet& estimate, const PartSet& truth, int parts) {
  if (parts <= 0) throw Error("assembly accuracy needs at least one part");
  int right = 0;
  for (int p = 0; p < parts; ++p) right += estimate.contains(p) == truth.contains(p) ? 1 : 0;
  return static_cast<double>(right) / parts;
}

}  // namespace vp::assembly
