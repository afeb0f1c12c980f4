#include "line_art.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include "canny.hpp"

namespace vp::edges {

cv::Mat structure_tensor_orientation(const cv::Mat& mask, const cv::Mat& edges, double sigma) {
  cv::Mat ink;
  mask.convertTo(ink, CV_32F, 1.0 / 255.0);
  cv::Mat gx, gy;
  cv::Sobel(ink, gx, CV_32F, 1, 0, 3, 1, 0, cv::BORDER_REPLICATE);
  cv::Sobel(ink, gy, CV_32F, 0, 1, 3, 1, 0, cv::BORDER_REPLICATE);
  cv::Mat jxx = gx.mul(gx), jyy = gy.mul(gy), jxy = gx.mul(gy);
  const cv::Size window(0, 0);
  cv::GaussianBlur(jxx, jxx, window, sigma, sigma, cv::BORDER_REPLICATE);
  cv::GaussianBlur(jyy, jyy, window, sigma, sigma, cv::BORDER_REPLICATE);
  cv::GaussianBlur(jxy, jxy, window, sigma, sigma, cv::BORDER_REPLICATE);

  cv::Mat orientation = cv::Mat::zeros(mask.size(), CV_32F);
  for (int y = 0; y < mask.rows; ++y) {
    const uchar* edge = edges.ptr<uchar>(y);
    const float* xx = jxx.ptr<float>(y);
    const float* yy = jyy.ptr<float>(y);
    const float* xy = jxy.ptr<float>(y);
    float* angle = orientation.ptr<float>(y);
    for (int x = 0; x < mask.cols; ++x) {
      if (edge[x] == 0) continue;
      // The dominant gradient direction is half the angle of (Jxx - Jyy, 2 Jxy); the line runs across it.
      const float gradient = 0.5F * std::atan2(2.0F * xy[x], xx[x] - yy[x]);
      angle[x] = vision::tangent_from_gradient(std::cos(gradient), std::sin(gradient));
    }
  }
  return orientation;
}

LineArtResult line_art_edges(const cv::Mat& gray, const LineArtSettings& s) {
  LineArtResult result;
  result.polarity = s.polarity;
  if (result.polarity == Polarity::automatic) {
    result.polarity = median_level(gray) >= 128 ? Polarity::dark_lines : Polarity::bright_lines;
  }
  cv::Mat mask;
  cv::threshold(gray, mask, s.threshold, 255,
                result.polarity == Polarity::dark_lines ? cv::THRESH_BINARY_INV : cv::THRESH_BINARY);
  if (result.polarity == Polarity::dark_lines) {
    // THRESH_BINARY_INV keeps v <= threshold; ink is strictly darker.
    mask.setTo(0, gray == s.threshold);
  }
  EdgeMap& map = result.map;
  if (s.thin) {
    cv::ximgproc::thinning(mask, map.edges, cv::ximgproc::THINNING_ZHANGSUEN);
  } else {
    map.edges = mask;
  }
  map.orientation = structure_tensor_orientation(mask, map.edges, s.orientation_sigma);
  return result;
}

}  // namespace vp::edges
