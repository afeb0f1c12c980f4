#pragma once
// vp.LineSet: straight line segments fitted to an image's edges — what the chamfer matcher
// rasterises into orientation channels, and the form its templates take. Provided by the `lines`
// plugin; any plugin may include this header to consume or produce it.
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>
#include <vp/payload.hpp>
#include <vp/vision/orientation.hpp>

namespace vp {

// A segment between two pixel centres (x right, y down), both ends included.
struct LineSegment {
  cv::Point2f a, b;

  [[nodiscard]] float length() const { return static_cast<float>(cv::norm(b - a)); }
  // Tangent angle in [0, π); 0 for a single point.
  [[nodiscard]] float orientation() const { return vision::fold_orientation(std::atan2(b.y - a.y, b.x - a.x)); }
};

struct LineSet {
  std::vector<LineSegment> segments;
  cv::Size size;  // the image the segments lie in
};

inline double total_length(const LineSet& lines) {
  double sum = 0;
  for (const LineSegment& s : lines.segments) sum += s.length();
  return sum;
}

// Why a line set is malformed (a negative size, a non-finite end point), or "" when it is sound.
// End points may lie outside the size: a template's lines are later shifted over the query.
inline std::string line_set_problem(const LineSet& lines) {
  if (lines.size.width < 0 || lines.size.height < 0) return "malformed line set: negative image size";
  for (const LineSegment& s : lines.segments) {
    if (!std::isfinite(s.a.x) || !std::isfinite(s.a.y) || !std::isfinite(s.b.x) || !std::isfinite(s.b.y)) {
      return "malformed line set: an end point is not a finite number";
    }
  }
  return "";
}

inline void to_json(const LineSet& lines, JsonWriter& out) {
  out.begin_object();
  out.field("segments", static_cast<std::int64_t>(lines.segments.size()));
  out.field("total_length", total_length(lines));
  out.field("width", lines.size.width);
  out.field("height", lines.size.height);
  out.end_object();
}

// The segments coloured by their orientation, on black.
inline void to_image(const LineSet& lines, cv::Mat& out) {
  if (std::string problem = line_set_problem(lines); !problem.empty()) throw Error(problem);
  out = cv::Mat::zeros(lines.size, CV_8UC3);
  for (const LineSegment& s : lines.segments) {
    const cv::Vec3b c = vision::orientation_colour(s.orientation());
    cv::line(out, cv::Point(cvRound(s.a.x), cvRound(s.a.y)), cv::Point(cvRound(s.b.x), cvRound(s.b.y)),
             cv::Scalar(c[0], c[1], c[2]));
  }
}

}  // namespace vp

VP_PAYLOAD_TYPE(
    vp::LineSet, "vp.LineSet",
    "Straight line segments (end points in pixels, x right / y down) fitted to an image's edges, with the image size");
