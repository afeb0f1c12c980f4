#pragma once
// The assembly state seen in voxel evidence, without training. The evidence grid holds each
// voxel's silhouettes mean-pooled over the views that see it. A part's presence score is, over
// its own voxels, either that mean (the paper's per-view confidences averaged) or the fraction of
// voxels inside all but at most `misses` of those silhouettes (a visual hull that forgives a bad
// view: an absent part seen against the background in two views is carved, however many views
// see it in front of other parts). The state is the valid (connected) one that keeps the parts
// scoring above the threshold and drops those below it, at the least cost.
#include <cstdint>
#include <vector>
#include <vp/vision/voxel_grid.hpp>

#include "assembly_graph.hpp"

namespace vp::assembly {

struct PartEvidence {
  double score = 0;  // mean evidence over the part's seen voxels, 0..1 for silhouettes
  int voxels = 0;    // the part's voxels that no other part shares (all of them, when every one is shared)
  int seen = 0;      // of them, seen by at least one view
};

enum class Evidence { hull, mean };

struct EvidenceRule {
  Evidence evidence = Evidence::hull;
  int misses = 1;  // hull: the silhouettes a voxel of a present part may fall outside of
};

// `voxels[p]`: part p's voxel indices into `grid` (part_voxels). A voxel two parts share (where
// they touch) counts for neither, unless a part has no other. Channel 0 is the evidence, the
// silhouettes (0 or 1) mean-pooled.
std::vector<PartEvidence> part_evidence(const VoxelGrid& grid, const std::vector<std::vector<std::uint32_t>>& voxels,
                                        const EvidenceRule& rule);

struct StateChoice {
  PartSet state;
  double objective = 0;       // Σ over the state's parts of (score − threshold)
  bool exact = true;          // every valid state was compared (else a greedy search and local moves)
  std::int64_t compared = 0;  // valid states compared
};

// The valid state that maximises Σ_{p ∈ state} (score_p − threshold): exactly, by enumerating
// every valid state when there are at most `exact_limit` (0: never); else from the best connected
// piece of the parts above the threshold, improved by single-part toggles that keep it valid.
StateChoice best_valid_state(const AssemblyGraph& graph, const std::vector<double>& scores, double threshold,
                             std::int64_t exact_limit = 1'000'000);

// The paper's assembly accuracy: the fraction of parts classified right (present or absent).
double assembly_accuracy(const PartSet& estimate, const PartSet& truth, int parts);

}  // namespace vp::assembly
