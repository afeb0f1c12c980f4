#include "digital_rays.hpp"
#include "ray_cast.hpp"

namespace vp::contour {

cv::Mat outer_contour_naive(const cv::Mat& edges, const RayCastSettings& settings) {
  cv::Mat outer = cv::Mat::zeros(edges.size(), CV_8U);
  for (const RayDirection& d : ray_directions(settings.rays, settings.max_length)) {
    const int major_extent = d.y_major ? edges.rows : edges.cols;
    const int minor_extent = d.y_major ? edges.cols : edges.rows;
    const std::vector<int> offset = line_offsets(major_extent, d.slope);
    auto edge = [&](int m, int u) { return (d.y_major ? edges.at<uchar>(m, u) : edges.at<uchar>(u, m)) != 0; };
    for (int y = 0; y < edges.rows; ++y) {
      for (int x = 0; x < edges.cols; ++x) {
        if (edges.at<uchar>(y, x) == 0 || outer.at<uchar>(y, x) != 0) continue;
        const int m0 = d.y_major ? y : x, u0 = d.y_major ? x : y;
        const int line = u0 - offset[static_cast<std::size_t>(m0)];
        bool free = true;
        for (int n = 1, previous_m = m0, previous_u = u0; n <= d.max_steps; ++n) {
          const int m = m0 + d.step * n;
          if (m < 0 || m >= major_extent) break;
          const int u = line + offset[static_cast<std::size_t>(m)];
          if (u < 0 || u >= minor_extent) break;
          const bool through_corner =
              settings.close_diagonal_gaps && u != previous_u && edge(previous_m, u) && edge(m, previous_u);
          if (edge(m, u) || through_corner) {
            free = false;
            break;
          }
          previous_m = m, previous_u = u;
        }
        if (free) outer.at<uchar>(y, x) = 255;
      }
    }
  }
  return outer;
}

}  // namespace vp::contour
