#include "coverage.hpp"

#include <opencv2/imgproc.hpp>
#include <vp/error.hpp>

namespace vp::lines {

double covered_fraction(const cv::Mat& edges, const std::vector<LineSegment>& segments, double radius) {
  if (edges.type() != CV_8UC1) throw Error("coverage needs an 8-bit, one-channel edge image");
  const int total = edges.empty() ? 0 : cv::countNonZero(edges);
  if (total == 0) return 1.0;
  constexpr int shift = 4;
  const auto fixed = [](cv::Point2f p) { return cv::Point(cvRound(p.x * (1 << shift)), cvRound(p.y * (1 << shift))); };
  cv::Mat canvas(edges.size(), CV_8U, cv::Scalar(255));
  for (const LineSegment& s : segments) cv::line(canvas, fixed(s.a), fixed(s.b), cv::Scalar(0), 1, cv::LINE_8, shift);
  cv::Mat distance;
  cv::distanceTransform(canvas, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  int covered = 0;
  for (int y = 0; y < edges.rows; ++y) {
    const uchar* e = edges.ptr<uchar>(y);
    const float* d = distance.ptr<float>(y);
    for (int x = 0; x < edges.cols; ++x) covered += (e[x] != 0 && d[x] <= radius + 1e-4) ? 1 : 0;
  }
  return covered / static_cast<double>(total);
}

}  // namespace vp::lines
