#include "ray_cast.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstring>

#include "digital_rays.hpp"

namespace vp::contour {

namespace {

// Points grouped by their major coordinate: those with major coordinate m are
// minor[start[m]] .. minor[start[m+1] - 1]; `id` is each one's index in the edge list.
struct Grouped {
  std::vector<int> start, minor, id;
};

// The non-zero pixels of an 8-bit map in row-major order, grouped by row. Skips empty runs eight
// bytes at a time: edge maps are mostly empty.
Grouped nonzero_by_row(const cv::Mat& edges, std::vector<cv::Point>& points) {
  Grouped g;
  g.start.assign(static_cast<std::size_t>(edges.rows) + 1, 0);
  for (int y = 0; y < edges.rows; ++y) {
    const uchar* row = edges.ptr<uchar>(y);
    int x = 0;
    for (; x + 8 <= edges.cols; x += 8) {
      std::uint64_t word;
      std::memcpy(&word, row + x, sizeof word);
      if (word == 0) continue;
      for (int i = 0; i < 8; ++i) {
        if (row[x + i] != 0) points.emplace_back(x + i, y);
      }
    }
    for (; x < edges.cols; ++x) {
      if (row[x] != 0) points.emplace_back(x, y);
    }
    g.start[static_cast<std::size_t>(y) + 1] = static_cast<int>(points.size());
  }
  g.minor.resize(points.size());
  g.id.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) g.minor[i] = points[i].x, g.id[i] = static_cast<int>(i);
  return g;
}

Grouped by_column(const std::vector<cv::Point>& points, int cols) {  // a counting sort on x
  Grouped g;
  g.start.assign(static_cast<std::size_t>(cols) + 1, 0);
  for (const cv::Point& p : points) ++g.start[static_cast<std::size_t>(p.x) + 1];
  for (int x = 0; x < cols; ++x) g.start[static_cast<std::size_t>(x) + 1] += g.start[static_cast<std::size_t>(x)];
  std::vector<int> next(g.start.begin(), g.start.end() - 1);
  g.minor.resize(points.size());
  g.id.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int slot = next[static_cast<std::size_t>(points[i].x)]++;
    g.minor[static_cast<std::size_t>(slot)] = points[i].y;
    g.id[static_cast<std::size_t>(slot)] = static_cast<int>(i);
  }
  return g;
}

bool is_edge(const cv::Mat& edges, bool y_major, int major, int minor) {
  return (y_major ? edges.at<uchar>(major, minor) : edges.at<uchar>(minor, major)) != 0;
}

// One direction: walk the major axis from the far end of the rays back, keeping for every line the
// major coordinate of the nearest blocker already passed, i.e. the first one the ray would meet.
void sweep(const cv::Mat& edges, const Grouped& points, int major_extent, int minor_extent, const RayDirection& d,
           bool close_diagonal_gaps, std::vector<int>& nearest, std::vector<std::uint8_t>& outer) {
  const std::vector<int> offset = line_offsets(major_extent, d.slope);
  const auto [lowest, highest] = std::minmax_element(offset.begin(), offset.end());
  const int base = *highest;  // line index c = u - offset[m] + base is in [0, minor_extent + highest - lowest)
  const std::int64_t max_steps = std::min(d.max_steps, major_extent);
  const int none = d.step > 0 ? INT_MAX : INT_MIN;  // no blocker: farther than any ray reaches
  nearest.assign(static_cast<std::size_t>(minor_extent + *highest - *lowest), none);

  for (int i = 0; i < major_extent; ++i) {
    const int m = d.step > 0 ? major_extent - 1 - i : i;
    const int shift = base - offset[static_cast<std::size_t>(m)];
    const auto begin = static_cast<std::size_t>(points.start[static_cast<std::size_t>(m)]);
    const auto end = static_cast<std::size_t>(points.start[static_cast<std::size_t>(m) + 1]);
    // A line holds one pixel per row, so a pixel's own update never reaches another's question.
    for (std::size_t e = begin; e < end; ++e) {
      int& blocker = nearest[static_cast<std::size_t>(points.minor[e] + shift)];
      if (d.step * (static_cast<std::int64_t>(blocker) - m) > max_steps) outer[static_cast<std::size_t>(points.id[e])] = 1;
      blocker = m;
    }
    // Rays that step diagonally from the previous row a into this one slip between two edge pixels
    // touching at a corner, (a, u + s) and (m, u): that step blocks them as a pixel here would.
    const int a = m - d.step;
    if (!close_diagonal_gaps || a < 0 || a >= major_extent) continue;
    const int s = offset[static_cast<std::size_t>(m)] - offset[static_cast<std::size_t>(a)];
    if (s == 0) continue;
    for (std::size_t e = begin; e < end; ++e) {
      const int u = points.minor[e];
      if (u + s >= 0 && u + s < minor_extent && is_edge(edges, d.y_major, a, u + s)) {
        nearest[static_cast<std::size_t>(u + s + shift)] = m;
      }
    }
  }
}

}  // namespace

std::vector<cv::Point> outer_contour_points(const cv::Mat& edges, const RayCastSettings& settings) {
  CV_Assert(edges.type() == CV_8UC1);
  std::vector<cv::Point> points;
  if (edges.empty()) return points;
  const Grouped rows = nonzero_by_row(edges, points);
  if (points.empty()) return points;

  std::vector<std::uint8_t> outer(points.size(), 0);
  std::vector<int> nearest;
  Grouped columns;
  for (const RayDirection& d : ray_directions(settings.rays, settings.max_length)) {
    if (d.y_major) {
      sweep(edges, rows, edges.rows, edges.cols, d, settings.close_diagonal_gaps, nearest, outer);
    } else {
      if (columns.start.empty()) columns = by_column(points, edges.cols);
      sweep(edges, columns, edges.cols, edges.rows, d, settings.close_diagonal_gaps, nearest, outer);
    }
  }
  std::vector<cv::Point> contour;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (outer[i] != 0) contour.push_back(points[i]);
  }
  return contour;
}

cv::Mat outer_contour(const cv::Mat& edges, const RayCastSettings& settings) {
  cv::Mat mask = cv::Mat::zeros(edges.size(), CV_8U);
  for (const cv::Point& p : outer_contour_points(edges, settings)) mask.at<uchar>(p) = 255;
  return mask;
}

}  // namespace vp::contour
