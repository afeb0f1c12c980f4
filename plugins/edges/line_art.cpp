#include "line_art.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "canny.hpp"
#include "thinning.hpp"

namespace vp::edges {

cv::Mat line_orientation(const cv::Mat& lines, int radius) {
  cv::Mat orientation = cv::Mat::zeros(lines.size(), CV_32F);
  for (int y = 0; y < lines.rows; ++y) {
    const uchar* row = lines.ptr<uchar>(y);
    for (int x = 0; x < lines.cols; ++x) {
      if (row[x] == 0) continue;
      // Second moments of the neighbours' offsets; the axis of the largest one runs along the line.
      int n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
      for (int v = std::max(0, y - radius); v <= std::min(lines.rows - 1, y + radius); ++v) {
        const uchar* near = lines.ptr<uchar>(v);
        for (int u = std::max(0, x - radius); u <= std::min(lines.cols - 1, x + radius); ++u) {
          if (near[u] == 0) continue;
          const int dx = u - x, dy = v - y;
          ++n, sx += dx, sy += dy, sxx += dx * dx, syy += dy * dy, sxy += dx * dy;
        }
      }
      if (n < 2) continue;
      const double cxx = sxx - static_cast<double>(sx) * sx / n, cyy = syy - static_cast<double>(sy) * sy / n;
      const double cxy = sxy - static_cast<double>(sx) * sy / n;
      orientation.at<float>(y, x) = vision::fold_orientation(static_cast<float>(0.5 * std::atan2(2 * cxy, cxx - cyy)));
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
  // Ink is strictly darker (v <= threshold - 1, what THRESH_BINARY_INV keeps) or strictly brighter.
  const bool dark = result.polarity == Polarity::dark_lines;
  cv::Mat mask;
  cv::threshold(gray, mask, dark ? s.threshold - 1 : s.threshold, 255,
                dark ? cv::THRESH_BINARY_INV : cv::THRESH_BINARY);
  EdgeMap& map = result.map;
  map.edges = s.thin ? zhang_suen_thinning(mask) : mask;
  map.orientation = line_orientation(map.edges, s.orientation_radius);
  return result;
}

}  // namespace vp::edges
