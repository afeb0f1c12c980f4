#pragma once
// Topological ordering of the stage graph, with the members of every cycle when there is none.
#include <cstddef>
#include <vector>

namespace vp::engine {

struct Edge {
  std::size_t from, to;
};

struct GraphOrder {
  std::vector<std::size_t> order;                // members reachable in dependency order
  std::vector<std::vector<std::size_t>> cycles;  // each as a path a -> b -> ... (back to the first)
};

// Orders `members` so that every edge goes forward; among ready nodes the smallest index comes
// first, so the order is deterministic and follows the file where it can.
GraphOrder topological_order(const std::vector<std::size_t>& members, const std::vector<Edge>& edges);

}  // namespace vp::engine
