#pragma once
// Zhang-Suen thinning of a binary image, the same result as cv::ximgproc::thinning
// (THINNING_ZHANGSUEN) but visiting only the ink pixels still alive instead of every pixel on
// every pass: a manual page is ~2% ink (docs/PERFORMANCE.md has both timings).
#include <opencv2/core.hpp>

namespace vp::edges {

// `binary` is 8-bit, non-zero = ink. Returns 255 on the skeleton, 0 elsewhere. Like OpenCV's,
// pixels on the image border are never removed.
cv::Mat zhang_suen_thinning(const cv::Mat& binary);

}  // namespace vp::edges
