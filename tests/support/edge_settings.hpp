#pragma once
// The edges.Canny settings of pipelines/edges_contours.yaml, for the tests and benchmarks that
// measure the shipped pipeline's edges without running it (keep the two in step).
#include "canny.hpp"

namespace vp::test {

inline edges::CannySettings shipped_canny_settings() {
  edges::CannySettings s;
  s.sigma = 1.4;
  s.median_ksize = 3;
  s.low = 40;
  s.high = 120;
  return s;
}

}  // namespace vp::test
