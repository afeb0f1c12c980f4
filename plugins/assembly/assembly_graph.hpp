#pragma once
// An assembly as the paper's undirected graph: parts are vertices, an edge joins two parts that
// touch. A valid assembly state is a non-empty connected subgraph: one rigid body, not several
// that could move freely of each other.
#include <string>
#include <utility>
#include <vector>

#include "part_set.hpp"

namespace vp::assembly {

class AssemblyGraph {
 public:
  // Throws vp::Error when there are no parts, more than PartSet::kCapacity, or a name twice.
  explicit AssemblyGraph(std::vector<std::string> parts);

  // Joins two parts (a no-op when they are joined). Throws on a part out of range or a loop.
  void connect(int a, int b);

  [[nodiscard]] int size() const { return static_cast<int>(names_.size()); }
  [[nodiscard]] const std::string& name(int part) const { return names_[static_cast<std::size_t>(part)]; }
  // The index of the part called `name`, or -1.
  [[nodiscard]] int find(const std::string& name) const;
  [[nodiscard]] const PartSet& neighbours(int part) const { return adjacent_[static_cast<std::size_t>(part)]; }
  // Every part.
  [[nodiscard]] PartSet all() const;
  // Each edge once, (a, b) with a < b, by a then b.
  [[nodiscard]] std::vector<std::pair<int, int>> edges() const;
  // Whether `state` is a valid assembly state: non-empty, its parts one connected piece.
  [[nodiscard]] bool is_valid_state(const PartSet& state) const;

 private:
  std::vector<std::string> names_;
  std::vector<PartSet> adjacent_;
};

// "{a, b, c}" by the parts' names, in index order: how states are printed.
std::string describe(const AssemblyGraph& graph, const PartSet& state);

}  // namespace vp::assembly
