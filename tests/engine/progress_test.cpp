#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "run/progress.hpp"

namespace vp::engine {
namespace {

TEST(Progress, RateAndEta) {
  EXPECT_EQ(Progress::rate_text(50, 150, 10.0), "5.0 items/s, ETA 0m20s");
  EXPECT_EQ(Progress::rate_text(10, 100010, 1.0), "10.0 items/s, ETA 2h46m");
  EXPECT_EQ(Progress::rate_text(0, 10, 1.0), "-- items/s, ETA --");
}

}  // namespace
}  // namespace vp::engine
