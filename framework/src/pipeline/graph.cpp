#include "pipeline/graph.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <queue>
#include <set>

namespace vp::engine {

namespace {

// Finds one cycle through `start` using only nodes in `pool`, as a path starting at `start`.
std::vector<std::size_t> cycle_through(std::size_t start, const std::set<std::size_t>& pool,
                                       const std::map<std::size_t, std::vector<std::size_t>>& next) {
  std::vector<std::size_t> path{start};
  std::set<std::size_t> visited{start};
  std::function<bool(std::size_t)> dfs = [&](std::size_t at) {
    auto it = next.find(at);
    if (it == next.end()) return false;
    for (std::size_t to : it->second) {
      if (!pool.count(to)) continue;
      if (to == start) return true;
      if (!visited.insert(to).second) continue;
      path.push_back(to);
      if (dfs(to)) return true;
      path.pop_back();
    }
    return false;
  };
  return dfs(start) ? path : std::vector<std::size_t>{};
}

}  // namespace

GraphOrder topological_order(const std::vector<std::size_t>& members, const std::vector<Edge>& edges) {
  std::set<std::size_t> member_set(members.begin(), members.end());
  std::map<std::size_t, std::vector<std::size_t>> next;
  std::map<std::size_t, int> indegree;
  for (std::size_t m : members) indegree[m] = 0;
  for (const Edge& e : edges) {
    if (!member_set.count(e.from) || !member_set.count(e.to)) continue;
    next[e.from].push_back(e.to);
    ++indegree[e.to];
  }

  GraphOrder result;
  std::priority_queue<std::size_t, std::vector<std::size_t>, std::greater<>> ready;
  for (const auto& [m, d] : indegree) {
    if (d == 0) ready.push(m);
  }
  while (!ready.empty()) {
    std::size_t m = ready.top();
    ready.pop();
    result.order.push_back(m);
    for (std::size_t to : next[m]) {
      if (--indegree[to] == 0) ready.push(to);
    }
  }

  // Whatever was not ordered lies on or behind a cycle. Report each cycle once.
  std::set<std::size_t> left;
  for (const auto& [m, d] : indegree) {
    if (d > 0) left.insert(m);
  }
  std::set<std::size_t> reported;
  for (std::size_t m : left) {
    if (reported.count(m)) continue;
    std::vector<std::size_t> cycle = cycle_through(m, left, next);
    if (cycle.empty()) continue;  // only downstream of a cycle
    bool fresh = std::none_of(cycle.begin(), cycle.end(), [&](std::size_t c) { return reported.count(c) > 0; });
    reported.insert(cycle.begin(), cycle.end());
    if (fresh) result.cycles.push_back(std::move(cycle));
  }
  return result;
}

}  // namespace vp::engine
