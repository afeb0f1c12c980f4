#pragma once
// The homography a pipeline wrote to results.jsonl (outputs.<port>: H as 9 numbers, row-major),
// read back as a vp::Homography, so that tests map points through it with vp::apply.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <vp/vision/homography.hpp>

namespace vp::test {

inline Homography written_homography(const nlohmann::json& written) {
  Homography h;
  EXPECT_EQ(written["H"].size(), 9u) << written.dump();
  for (std::size_t i = 0; i < 9 && i < written["H"].size(); ++i) h.H.val[i] = written["H"][i].get<double>();
  return h;
}

}  // namespace vp::test
