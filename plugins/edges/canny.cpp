#include "canny.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <opencv2/imgproc.hpp>
#include <vector>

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

namespace {

// Per pixel, the derivatives of the channel whose gradient is the strongest there (|gx| + |gy|,
// the first of equals). Restrict-qualified rows of 16-bit values: the compiler vectorises it.
void strongest_of_three(const short* __restrict x0, const short* __restrict y0, const short* __restrict x1,
                        const short* __restrict y1, const short* __restrict x2, const short* __restrict y2,
                        short* __restrict gx, short* __restrict gy, int n) {
  for (int x = 0; x < n; ++x) {
    const auto m0 = static_cast<short>(std::abs(x0[x]) + std::abs(y0[x]));
    const auto m1 = static_cast<short>(std::abs(x1[x]) + std::abs(y1[x]));
    const auto m2 = static_cast<short>(std::abs(x2[x]) + std::abs(y2[x]));
    const bool first = m1 > m0;
    const short m01 = first ? m1 : m0, sx = first ? x1[x] : x0[x], sy = first ? y1[x] : y0[x];
    const bool second = m2 > m01;
    gx[x] = second ? x2[x] : sx;
    gy[x] = second ? y2[x] : sy;
  }
}

// The 3×3 Sobel derivatives of an 8-bit image; of a colour image's three channels, per pixel,
// the strongest channel's.
void sobel_gradients(const cv::Mat& smooth, cv::Mat& dx, cv::Mat& dy) {
  if (smooth.channels() == 1) {
    cv::Sobel(smooth, dx, CV_16S, 1, 0, 3, 1, 0, cv::BORDER_REPLICATE);
    cv::Sobel(smooth, dy, CV_16S, 0, 1, 3, 1, 0, cv::BORDER_REPLICATE);
    return;
  }
  // Planes, not cv::Canny's own three-channel gradients: its per-pixel choice is a scalar loop
  // seven times slower than this one.
  std::vector<cv::Mat> planes;
  cv::split(smooth, planes);
  std::array<cv::Mat, 3> gx, gy;
  for (std::size_t c = 0; c < 3; ++c) sobel_gradients(planes[c], gx[c], gy[c]);
  dx.create(smooth.size(), CV_16S);
  dy.create(smooth.size(), CV_16S);
  for (int y = 0; y < smooth.rows; ++y) {
    strongest_of_three(gx[0].ptr<short>(y), gy[0].ptr<short>(y), gx[1].ptr<short>(y), gy[1].ptr<short>(y),
                       gx[2].ptr<short>(y), gy[2].ptr<short>(y), dx.ptr<short>(y), dy.ptr<short>(y), smooth.cols);
  }
}

}  // namespace

CannyResult canny_edges(const cv::Mat& image, const CannySettings& s) {
  // Fresh buffers: `image` may be the source's own pixels, which other stages read too.
  cv::Mat smooth = image;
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
    cv::Mat gray = smooth;
    if (smooth.channels() == 3) cv::cvtColor(smooth, gray, cv::COLOR_BGR2GRAY);
    const double m = median_level(gray);
    result.low = std::max(0.0, (1.0 - s.auto_spread) * m);
    result.high = std::min(255.0, (1.0 + s.auto_spread) * m);
  }

  // One Sobel pass feeds both Canny and the orientations, so they agree pixel for pixel.
  cv::Mat dx, dy;
  sobel_gradients(smooth, dx, dy);
  EdgeMap& map = result.map;
  cv::Canny(dx, dy, map.edges, result.low, result.high, s.l2_gradient);

  map.orientation = cv::Mat::zeros(image.size(), CV_32F);
  for (int y = 0; y < image.rows; ++y) {
    const uchar* edge = map.edges.ptr<uchar>(y);
    const short* gx = dx.ptr<short>(y);
    const short* gy = dy.ptr<short>(y);
    float* angle = map.orientation.ptr<float>(y);
    for (int x = 0; x < image.cols; ++x) {
      if (edge[x] != 0) angle[x] = vision::tangent_from_gradient(gx[x], gy[x]);
    }
  }
  return result;
}

}  // namespace vp::edges
