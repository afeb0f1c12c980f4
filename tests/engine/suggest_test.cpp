#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "pipeline/suggest.hpp"

namespace vp::engine {
namespace {

TEST(Suggest, FindsTyposAndIgnoresCase) {
  std::vector<std::string> names{"fdcm.Match", "fdcm.Field", "edges.Canny"};
  EXPECT_EQ(closest_match("fdcm.Mtch", names), "fdcm.Match");
  EXPECT_EQ(closest_match("edges.canny", names), "edges.Canny");
  EXPECT_EQ(did_you_mean("fdcm.Feild", names), "; did you mean 'fdcm.Field'?");
}

TEST(Suggest, StaysQuietForUnrelatedNames) {
  std::vector<std::string> names{"sigma", "ksize"};
  EXPECT_EQ(closest_match("threshold", names), "");
  EXPECT_EQ(closest_match("x", {"y"}), "");
  EXPECT_EQ(closest_match("anything", {}), "");
}

// Against one long list: a name asked again gets its answer again, and past the budget of distinct
// names no more are worked out (their errors stand without a hint).
TEST(Suggest, SuggestionsAnswerRepeatsAndStopAtTheirBudget) {
  Suggestions ids({"source", "edges", "contour"}, 2);
  EXPECT_EQ(ids.did_you_mean("sorce"), "; did you mean 'source'?");
  EXPECT_EQ(ids.did_you_mean("edgs"), "; did you mean 'edges'?");
  EXPECT_EQ(ids.did_you_mean("sorce"), "; did you mean 'source'?");
  EXPECT_EQ(ids.did_you_mean("contur"), "");
  EXPECT_EQ(ids.did_you_mean("edgs"), "; did you mean 'edges'?");
}

}  // namespace
}  // namespace vp::engine
