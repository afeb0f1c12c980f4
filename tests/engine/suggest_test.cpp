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

}  // namespace
}  // namespace vp::engine
