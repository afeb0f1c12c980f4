#pragma once
// Bringing any image the edge stages accept to 8-bit grayscale.
#include <opencv2/core.hpp>

namespace vp::edges {

// 1, 3 (BGR) or 4 (BGRA) channels of depth 8U, 16U (scaled by 1/257) or 32F (0..1, clamped).
// Throws vp::Error naming the problem for an empty image or another layout.
cv::Mat to_gray8(const cv::Mat& image);
// The same images brought to 8 bits per channel, colour kept: 1 channel, or 3 (BGR; BGRA loses its alpha).
cv::Mat to_8bit(const cv::Mat& image);

}  // namespace vp::edges
