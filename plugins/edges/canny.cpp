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

// Per pixel, the x and y derivatives of the channel whose gradient is the strongest there.
void strongest_channel(const cv::Mat& dx3, const cv::Mat& dy3, cv::Mat& dx, cv::Mat& dy) {
  dx.create(dx3.size(), CV_16S);
  dy.create(dx3.size(), CV_16S);
  for (int y = 0; y < dx3.rows; ++y) {
    const short* gx3 = dx3.ptr<short>(y);
    const short* gy3 = dy3.ptr<short>(y);
    short* gx = dx.ptr<short>(y);
    short* gy = dy.ptr<short>(y);
    for (int x = 0; x < dx3.cols; ++x) {
      int best = 0, strongest = -1;
      for (int c = 0; c < 3; ++c) {
        const int i = 3 * x + c, m = gx3[i] * gx3[i] + gy3[i] * gy3[i];
        if (m > strongest) {
          strongest = m;
          best = i;
        }
      }
      gx[x] = gx3[best];
      gy[x] = gy3[best];
    }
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
  cv::Sobel(smooth, dx, CV_16S, 1, 0, 3, 1, 0, cv::BORDER_REPLICATE);
  cv::Sobel(smooth, dy, CV_16S, 0, 1, 3, 1, 0, cv::BORDER_REPLICATE);
  if (smooth.channels() == 3) {
    cv::Mat dx3 = dx, dy3 = dy;
    strongest_channel(dx3, dy3, dx, dy);
  }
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
