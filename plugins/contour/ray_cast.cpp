#include "ray_cast.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "digital_rays.hpp"

namespace vp::contour {

namespace {

// Points grouped by their major coordinate: those with major coordinate m are
// minor[start[m]] .. minor[start[m+1] - 1]; `id` is each one's index in the edge list (edge
// pixels only; blockers need none).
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

Grouped by_row(const std::vector<cv::Point>& points, int rows) {  // points in row-major order
  Grouped g;
  g.start.assign(static_cast<std::size_t>(rows) + 1, 0);
  g.minor.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    ++g.start[static_cast<std::size_t>(points[i].y) + 1];
    g.minor[i] = points[i].x;
  }
  for (int y = 0; y < rows; ++y) g.start[static_cast<std::size_t>(y) + 1] += g.start[static_cast<std::size_t>(y)];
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

// The lower corner pixel of every diagonal step between edge pixels whose corners are both empty:
// for an upper pixel (x, y) it is (x, y + 1), whichever way the step goes. Row-major order.
std::vector<cv::Point> diagonal_gap_blockers(const cv::Mat& edges, const std::vector<cv::Point>& points) {
  std::vector<cv::Point> blockers;
  const int last_row = edges.rows - 1, last_col = edges.cols - 1;
  for (const cv::Point& p : points) {
    if (p.y == last_row) continue;
    const uchar* row = edges.ptr<uchar>(p.y);
    const uchar* below = edges.ptr<uchar>(p.y + 1);
    if (below[p.x] != 0) continue;
    const bool down_right = p.x < last_col && below[p.x + 1] != 0 && row[p.x + 1] == 0;
    const bool down_left = p.x > 0 && below[p.x - 1] != 0 && row[p.x - 1] == 0;
    if (down_right || down_left) blockers.emplace_back(p.x, p.y + 1);
  }
  return blockers;
}

// One direction: walk the major axis from the far end of the rays back, keeping for every line the
// major coordinate of the nearest blocker already passed, i.e. the first one the ray would meet.
void sweep(const Grouped& edges, const Grouped& extra_blockers, int major_extent, int minor_extent, const RayDirection& d,
           std::vector<int>& nearest, std::vector<std::uint8_t>& outer) {
  const std::vector<int> offset = line_offsets(major_extent, d.slope);
  const auto [lowest, highest] = std::minmax_element(offset.begin(), offset.end());
  const int base = *highest;  // line index c = u - offset[m] + base is in [0, minor_extent + highest - lowest)
  const int max_steps = std::min(d.max_steps, major_extent);
  const int none = d.step > 0 ? 3 * major_extent : -3 * major_extent;  // farther than any ray reaches
  nearest.assign(static_cast<std::size_t>(minor_extent + *highest - *lowest), none);

  for (int i = 0; i < major_extent; ++i) {
    const int m = d.step > 0 ? major_extent - 1 - i : i;
    const int shift = base - offset[static_cast<std::size_t>(m)];
    const auto begin = static_cast<std::size_t>(edges.start[static_cast<std::size_t>(m)]);
    const auto end = static_cast<std::size_t>(edges.start[static_cast<std::size_t>(m) + 1]);
    // A line holds one pixel per row, so a pixel's own update never reaches another's question.
    for (std::size_t e = begin; e < end; ++e) {
      int& blocker = nearest[static_cast<std::size_t>(edges.minor[e] + shift)];
      if (d.step * (blocker - m) > max_steps) outer[static_cast<std::size_t>(edges.id[e])] = 1;
      blocker = m;
    }
    const auto extra_end = static_cast<std::size_t>(extra_blockers.start[static_cast<std::size_t>(m) + 1]);
    for (auto b = static_cast<std::size_t>(extra_blockers.start[static_cast<std::size_t>(m)]); b < extra_end; ++b) {
      nearest[static_cast<std::size_t>(extra_blockers.minor[b] + shift)] = m;
    }
  }
}

}  // namespace

cv::Mat ray_blockers(const cv::Mat& edges, bool close_diagonal_gaps) {
  cv::Mat blockers = edges != 0;
  if (!close_diagonal_gaps) return blockers;
  std::vector<cv::Point> points;
  cv::findNonZero(edges, points);
  for (const cv::Point& p : diagonal_gap_blockers(edges, points)) blockers.at<uchar>(p) = 255;
  return blockers;
}

std::vector<cv::Point> outer_contour_points(const cv::Mat& edges, const RayCastSettings& settings) {
  CV_Assert(edges.type() == CV_8UC1);
  std::vector<cv::Point> points;
  if (edges.empty()) return points;
  const Grouped rows = nonzero_by_row(edges, points);
  if (points.empty()) return points;
  std::vector<cv::Point> extra;
  if (settings.close_diagonal_gaps) extra = diagonal_gap_blockers(edges, points);
  const Grouped rows_extra = by_row(extra, edges.rows);

  std::vector<std::uint8_t> outer(points.size(), 0);
  std::vector<int> nearest;
  Grouped columns, columns_extra;
  for (const RayDirection& d : ray_directions(settings.rays, settings.max_length)) {
    if (d.y_major) {
      sweep(rows, rows_extra, edges.rows, edges.cols, d, nearest, outer);
    } else {
      if (columns.start.empty()) columns = by_column(points, edges.cols), columns_extra = by_column(extra, edges.cols);
      sweep(columns, columns_extra, edges.cols, edges.rows, d, nearest, outer);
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
