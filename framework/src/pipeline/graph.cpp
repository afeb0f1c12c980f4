#include "pipeline/graph.hpp"

#include <algorithm>
#include <deque>
#include <queue>
#include <unordered_map>

namespace vp::engine {

namespace {

// The members as positions 0..n−1 with the edges between them. Every step below is linear in the
// members and edges, and none recurses: a chain of 100,000 stages is one more pipeline.
struct Positions {
  std::vector<std::size_t> member;             // by position
  std::vector<std::vector<std::size_t>> next;  // by position: the positions it leads to
};

Positions positions_of(const std::vector<std::size_t>& members, const std::vector<Edge>& edges) {
  Positions g;
  std::unordered_map<std::size_t, std::size_t> position;
  for (std::size_t m : members) {
    if (position.emplace(m, g.member.size()).second) g.member.push_back(m);
  }
  g.next.resize(g.member.size());
  for (const Edge& e : edges) {
    auto from = position.find(e.from), to = position.find(e.to);
    if (from != position.end() && to != position.end()) g.next[from->second].push_back(to->second);
  }
  return g;
}

// The strongly connected components among the positions `in` marks (Tarjan's, with an explicit
// stack), each with more than one member or a loop onto itself.
std::vector<std::vector<std::size_t>> cyclic_components(const Positions& g, const std::vector<char>& in) {
  const std::size_t n = g.member.size();
  std::vector<long> index(n, -1), low(n, 0);
  std::vector<char> on_stack(n, 0);
  std::vector<std::size_t> stack;
  struct Frame {
    std::size_t at, edge;
  };
  std::vector<Frame> calls;
  std::vector<std::vector<std::size_t>> out;
  long counter = 0;
  auto enter = [&](std::size_t v) {
    index[v] = low[v] = counter++;
    stack.push_back(v);
    on_stack[v] = 1;
    calls.push_back({v, 0});
  };
  for (std::size_t s = 0; s < n; ++s) {
    if (!in[s] || index[s] >= 0) continue;
    enter(s);
    while (!calls.empty()) {
      const std::size_t v = calls.back().at;
      if (calls.back().edge < g.next[v].size()) {
        const std::size_t w = g.next[v][calls.back().edge++];
        if (!in[w]) continue;
        if (index[w] < 0) {
          enter(w);
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      calls.pop_back();
      if (!calls.empty()) low[calls.back().at] = std::min(low[calls.back().at], low[v]);
      if (low[v] != index[v]) continue;
      std::vector<std::size_t> component;
      std::size_t w = 0;
      do {
        w = stack.back();
        stack.pop_back();
        on_stack[w] = 0;
        component.push_back(w);
      } while (w != v);
      const bool loops = std::find(g.next[v].begin(), g.next[v].end(), v) != g.next[v].end();
      if (component.size() > 1 || loops) out.push_back(std::move(component));
    }
  }
  return out;
}

// A shortest cycle through the component's first member (by index in the file), found by a
// breadth-first search inside the component: the path from it to the member that leads back.
std::vector<std::size_t> cycle_in(const Positions& g, const std::vector<std::size_t>& component,
                                  std::vector<long>& parent, std::vector<char>& inside) {
  const std::size_t start = *std::min_element(component.begin(), component.end(),
                                              [&](std::size_t a, std::size_t b) { return g.member[a] < g.member[b]; });
  for (std::size_t v : component) inside[v] = 1;
  std::deque<std::size_t> queue{start};
  parent[start] = static_cast<long>(start);
  std::size_t last = start;
  bool closed = false;
  while (!queue.empty() && !closed) {
    const std::size_t v = queue.front();
    queue.pop_front();
    for (std::size_t w : g.next[v]) {
      if (!inside[w]) continue;
      if (w == start) {
        last = v;
        closed = true;
        break;
      }
      if (parent[w] < 0) {
        parent[w] = static_cast<long>(v);
        queue.push_back(w);
      }
    }
  }
  std::vector<std::size_t> path;
  for (std::size_t v = last;; v = static_cast<std::size_t>(parent[v])) {
    path.push_back(g.member[v]);
    if (v == start) break;
  }
  std::reverse(path.begin(), path.end());
  for (std::size_t v : component) {
    inside[v] = 0;
    parent[v] = -1;
  }
  return path;
}

}  // namespace

GraphOrder topological_order(const std::vector<std::size_t>& members, const std::vector<Edge>& edges) {
  const Positions g = positions_of(members, edges);
  const std::size_t n = g.member.size();
  std::vector<long> indegree(n, 0);
  for (const std::vector<std::size_t>& to : g.next) {
    for (std::size_t w : to) ++indegree[w];
  }
  GraphOrder result;
  auto later = [&](std::size_t a, std::size_t b) { return g.member[a] > g.member[b]; };
  std::priority_queue<std::size_t, std::vector<std::size_t>, decltype(later)> ready(later);
  for (std::size_t v = 0; v < n; ++v) {
    if (indegree[v] == 0) ready.push(v);
  }
  while (!ready.empty()) {
    const std::size_t v = ready.top();
    ready.pop();
    result.order.push_back(g.member[v]);
    for (std::size_t w : g.next[v]) {
      if (--indegree[w] == 0) ready.push(w);
    }
  }
  // Whatever was not ordered lies on a cycle or behind one: each cycle is reported once, as one
  // path through its component; what merely follows a cycle is not reported.
  std::vector<char> left(n);
  for (std::size_t v = 0; v < n; ++v) left[v] = indegree[v] > 0 ? 1 : 0;
  std::vector<long> parent(n, -1);
  std::vector<char> inside(n, 0);
  for (const std::vector<std::size_t>& component : cyclic_components(g, left)) {
    result.cycles.push_back(cycle_in(g, component, parent, inside));
  }
  std::sort(result.cycles.begin(), result.cycles.end(),
            [](const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) { return a.front() < b.front(); });
  return result;
}

}  // namespace vp::engine
