#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "pipeline/graph.hpp"

namespace vp::engine {
namespace {

TEST(TopologicalOrder, OrdersDependenciesFirstAndFollowsIndexOtherwise) {
  // 3 -> 1 -> 0, 2 independent
  GraphOrder g = topological_order({0, 1, 2, 3}, {{3, 1}, {1, 0}});
  EXPECT_EQ(g.order, (std::vector<std::size_t>{2, 3, 1, 0}));
  EXPECT_TRUE(g.cycles.empty());
}

TEST(TopologicalOrder, ReportsEachCycleOnceAndNotWhatMerelyFollowsIt) {
  // 0 -> 1 -> 2 -> 0 is a cycle; 3 depends on it; 4 -> 4 is another.
  GraphOrder g = topological_order({0, 1, 2, 3, 4}, {{0, 1}, {1, 2}, {2, 0}, {2, 3}, {4, 4}});
  EXPECT_TRUE(g.order.empty());
  ASSERT_EQ(g.cycles.size(), 2u);
  EXPECT_EQ(g.cycles[0], (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(g.cycles[1], (std::vector<std::size_t>{4}));
}

}  // namespace
}  // namespace vp::engine
