#pragma once
// Whether two images are the same: size, type and every value (the image decode tests compare
// ours with cv::imread's).
#include <opencv2/core.hpp>

namespace vp::test {

inline bool same_pixels(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && (a.empty() || cv::norm(a, b, cv::NORM_INF) == 0);
}

}  // namespace vp::test
