#include "canny.hpp"

#include <algorithm>
#include <array>
#include <opencv2/imgproc.hpp>

namespace vp::edges {

int median_level(const cv::Mat& gray) {
  std::array<std::size_t, 256> histogram{};
  for (int y = 0; y < gray.rows; ++y) {
    const uchar* row = gray.ptr<uchar>(y);
    for (int x = 0; x < gray.cols; ++x) ++histogram[row[x]];
  }
  const std::size_t half = (gray.total() + 1) / 2;
  std::size_t seen = 0;
  for (int level = 0; level < 256; ++level) {
    seen += histogram[level];
    if (seen >= half) return level;
  }
  return 255;
}

CannyResult canny_edges(const cv::Mat& gray, const CannySettings& s) {
  // Fresh buffers: `gray` may be the source's own pixels, which other stages read too.
  cv::Mat smooth = gray;
  if (s.sigma > 0) {
    cv::Mat blurred;
    cv::GaussianBlur(smooth, blurred, cv::Size(s.gaussian_ksize, s.gaussian_ksize), s.sigma, s.sigma,
                     cv::BORDER_REPLICATE);
    smooth = blurred;
  }
  if (s.median_ksize > 0) {
    cv::Mat filtered;
    cv::medianBlur(smooth, filtered, s.median_ksize);
    smooth = filtered;
  }

  CannyResult result;
  result.low = s.low;
  result.high = s.high;
  if (s.auto_threshold) {
    const double m = median_level(smooth);
    result.low = std::max(0.0, (1.0 - s.auto_spread) * m);
    result.high = std::min(255.0, (1.0 + s.auto_spread) * m);
  }

  // One Sobel pass feeds both Canny and the orientations, so they agree pixel for pixel.
  cv::Mat dx, dy;
  cv::Sobel(smooth, dx, CV_16S, 1, 0, 3, 1, 0, cv::BORDER_REPLICATE);
  cv::Sobel(smooth, dy, CV_16S, 0, 1, 3, 1, 0, cv::BORDER_REPLICATE);
  EdgeMap& map = result.map;
  cv::Canny(dx, dy, map.edges, result.low, result.high, s.l2_gradient);

  map.orientation = cv::Mat::zeros(gray.size(), CV_32F);
  for (int y = 0; y < gray.rows; ++y) {
    const uchar* edge = map.edges.ptr<uchar>(y);
    const short* gx = dx.ptr<short>(y);
    const short* gy = dy.ptr<short>(y);
    float* angle = map.orientation.ptr<float>(y);
    for (int x = 0; x < gray.cols; ++x) {
      if (edge[x] != 0) angle[x] = vision::tangent_from_gradient(gx[x], gy[x]);
    }
  }
  return result;
}

}  // namespace vp::edges
