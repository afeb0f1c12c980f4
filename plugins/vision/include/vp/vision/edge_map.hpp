#pragma once
// vp.EdgeMap: a binary edge image with the orientation of every edge pixel — what the contour
// stages and the chamfer matcher consume. Provided by the `edges` plugin; any plugin may include
// this header to consume or produce it.
#include <opencv2/core.hpp>
#include <string>
#include <vp/payload.hpp>
#include <vp/vision/orientation.hpp>

namespace vp {

struct EdgeMap {
  cv::Mat edges;        // CV_8UC1: 255 on edge pixels, 0 elsewhere
  cv::Mat orientation;  // CV_32FC1, same size: tangent angle in [0, π) on edge pixels, 0 elsewhere
};

// Why an edge map is malformed (layouts, sizes, non-finite orientations), or "" when it is sound.
inline std::string edge_map_problem(const EdgeMap& e) {
  if (e.edges.type() != CV_8UC1 || e.orientation.type() != CV_32FC1 || e.orientation.size() != e.edges.size()) {
    return "malformed edge map: needs 8-bit edges and a 32-bit float orientation image of the same size";
  }
  if (!e.orientation.empty() && !cv::checkRange(e.orientation))
    return "malformed edge map: an orientation is not a finite number";
  return "";
}

inline void to_json(const EdgeMap& e, JsonWriter& out) {
  out.begin_object();
  out.field("width", e.edges.cols);
  out.field("height", e.edges.rows);
  out.field("edge_pixels", e.edges.empty() ? 0 : cv::countNonZero(e.edges));
  out.end_object();
}

// Edge pixels coloured by their orientation, on black.
inline void to_image(const EdgeMap& e, cv::Mat& out) {
  if (std::string problem = edge_map_problem(e); !problem.empty()) throw Error(problem);
  out = cv::Mat::zeros(e.edges.size(), CV_8UC3);
  for (int y = 0; y < e.edges.rows; ++y) {
    const uchar* edge = e.edges.ptr<uchar>(y);
    const float* angle = e.orientation.ptr<float>(y);
    auto* pixel = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < e.edges.cols; ++x) {
      if (edge[x] != 0) pixel[x] = vision::orientation_colour(angle[x]);
    }
  }
}

}  // namespace vp

VP_PAYLOAD_TYPE(
    vp::EdgeMap, "vp.EdgeMap",
    "Binary edge map (8-bit, 255 = edge) with each edge pixel's tangent orientation in [0, pi) (32-bit float)");
