#pragma once
// vp.Contour: the pixels of an object's outer contour, with their orientations — what the shape
// stages normalise and the matcher compares. Provided by the `contour` plugin.
#include <cmath>
#include <opencv2/core.hpp>
#include <string>
#include <vector>
#include <vp/payload.hpp>
#include <vp/vision/orientation.hpp>

namespace vp {

struct Contour {
  std::vector<cv::Point> points;    // contour pixels, in row-major order
  std::vector<float> orientations;  // tangent angle in [0, π) of each point
  cv::Size size;                    // the image the points lie in
};

// Why a contour is malformed (a negative size, not one finite orientation per point, a point
// outside its size), or "" when it is sound. Stages check what they receive: a contour may come
// from any plugin.
inline std::string contour_problem(const Contour& c) {
  if (c.size.width < 0 || c.size.height < 0) return "malformed contour: negative image size";
  if (c.orientations.size() != c.points.size()) return "malformed contour: not one orientation per point";
  for (float a : c.orientations) {
    if (!std::isfinite(a)) return "malformed contour: an orientation is not a finite number";
  }
  const cv::Rect bounds(0, 0, c.size.width, c.size.height);
  for (const cv::Point& p : c.points) {
    if (!bounds.contains(p)) return "malformed contour: a point lies outside its image size";
  }
  return "";
}

inline void to_json(const Contour& c, JsonWriter& out) {
  out.begin_object();
  out.field("points", static_cast<std::int64_t>(c.points.size()));
  out.field("width", c.size.width);
  out.field("height", c.size.height);
  out.end_object();
}

// Contour pixels coloured by their orientation, on black.
inline void to_image(const Contour& c, cv::Mat& out) {
  if (std::string problem = contour_problem(c); !problem.empty()) throw Error(problem);
  out = cv::Mat::zeros(c.size, CV_8UC3);
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    out.at<cv::Vec3b>(c.points[i]) = vision::orientation_colour(c.orientations[i]);
  }
}

}  // namespace vp

VP_PAYLOAD_TYPE(vp::Contour, "vp.Contour",
                "Outer-contour pixels (row-major) with each one's tangent orientation in [0, pi) and the image size");
