#include "assembly_graph.hpp"

#include <algorithm>
#include <set>
#include <vp/error.hpp>

namespace vp::assembly {

AssemblyGraph::AssemblyGraph(std::vector<std::string> parts) : names_(std::move(parts)), adjacent_(names_.size()) {
  if (names_.empty()) throw Error("an assembly needs at least one part");
  if (names_.size() > static_cast<std::size_t>(PartSet::kCapacity)) {
    throw Error("an assembly has at most " + std::to_string(PartSet::kCapacity) + " parts; this one has " +
                std::to_string(names_.size()));
  }
  std::set<std::string> seen;
  for (const std::string& n : names_) {
    if (n.empty()) throw Error("a part has no name");
    if (!seen.insert(n).second) throw Error("part '" + n + "' is named twice");
  }
}

void AssemblyGraph::connect(int a, int b) {
  if (a < 0 || b < 0 || a >= size() || b >= size()) {
    throw Error("a contact joins part " + std::to_string(a) + " and " + std::to_string(b) + " of an assembly of " +
                std::to_string(size()));
  }
  if (a == b) throw Error("part '" + name(a) + "' cannot touch itself");
  adjacent_[static_cast<std::size_t>(a)].insert(b);
  adjacent_[static_cast<std::size_t>(b)].insert(a);
}

int AssemblyGraph::find(const std::string& wanted) const {
  const auto it = std::find(names_.begin(), names_.end(), wanted);
  return it == names_.end() ? -1 : static_cast<int>(it - names_.begin());
}

PartSet AssemblyGraph::all() const {
  PartSet s;
  for (int i = 0; i < size(); ++i) s.insert(i);
  return s;
}

std::vector<std::pair<int, int>> AssemblyGraph::edges() const {
  std::vector<std::pair<int, int>> out;
  for (int a = 0; a < size(); ++a) {
    neighbours(a).for_each([&](int b) {
      if (a < b) out.emplace_back(a, b);
    });
  }
  return out;
}

bool AssemblyGraph::is_valid_state(const PartSet& state) const {
  const int start = state.first();
  if (start < 0) return false;
  PartSet reached, frontier;
  frontier.insert(start);
  while (!frontier.empty()) {
    reached |= frontier;
    PartSet next;
    frontier.for_each([&](int p) { next |= neighbours(p); });
    frontier = (next & state) - reached;
  }
  return reached == state;
}

std::string describe(const AssemblyGraph& graph, const PartSet& state) {
  std::string out = "{";
  state.for_each([&](int p) {
    if (out.size() > 1) out += ", ";
    out += graph.name(p);
  });
  return out + "}";
}

}  // namespace vp::assembly
