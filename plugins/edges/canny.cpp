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

namespace {

// Of a pixel's channels, the one whose gradient is the strongest (the first of equals): the one
// cv::Canny thresholds for a multi-channel gradient.
int strongest_channel(const short* gx, const short* gy, int channels) {
  int best = 0, strongest = -1;
  for (int c = 0; c < channels; ++c) {
    const int m = gx[c] * gx[c] + gy[c] * gy[c];
    if (m > strongest) {
      strongest = m;
      best = c;
    }
  }
  return best;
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

  // One Sobel pass feeds both Canny and the orientations, so they agree pixel for pixel. Of a
  // colour image's three gradients Canny takes, per pixel, the strongest; so do the orientations.
  cv::Mat dx, dy;
  cv::Sobel(smooth, dx, CV_16S, 1, 0, 3, 1, 0, cv::BORDER_REPLICATE);
  cv::Sobel(smooth, dy, CV_16S, 0, 1, 3, 1, 0, cv::BORDER_REPLICATE);
  EdgeMap& map = result.map;
  cv::Canny(dx, dy, map.edges, result.low, result.high, s.l2_gradient);

  map.orientation = cv::Mat::zeros(image.size(), CV_32F);
  const int channels = dx.channels();
  for (int y = 0; y < image.rows; ++y) {
    const uchar* edge = map.edges.ptr<uchar>(y);
    const short* gx = dx.ptr<short>(y);
    const short* gy = dy.ptr<short>(y);
    float* angle = map.orientation.ptr<float>(y);
    for (int x = 0; x < image.cols; ++x) {
      if (edge[x] == 0) continue;
      const int i = channels * x + strongest_channel(gx + channels * x, gy + channels * x, channels);
      angle[x] = vision::tangent_from_gradient(gx[i], gy[i]);
    }
  }
  return result;
}

}  // namespace vp::edges
