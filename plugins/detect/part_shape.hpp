#pragma once
// What the detector compares of a part, in a photo or in a manual's drawing alike: its outline
// (the outer contour, paper 000's ray casting), every edge on or inside it (creases, holes — what
// tells look-alike parts apart), the region it encloses, and its principal axis.
#include <opencv2/core.hpp>
#include <vector>
#include <vp/vision/contour.hpp>
#include <vp/vision/edge_map.hpp>

namespace vp::detect {

struct OrientedPoints {
  std::vector<cv::Point2f> points;
  std::vector<float> orientations;  // tangent angles in [0, π), one per point
  [[nodiscard]] std::size_t size() const { return points.size(); }
};

struct PartShape {
  OrientedPoints outline;       // the object's outer contour
  OrientedPoints edges;         // every edge pixel on or inside the outline
  cv::Mat mask;                 // CV_8U: 255 on and inside the outline
  cv::Point2d centre;           // of the outline's points
  double angle = 0;             // principal axis, radians in [0, 2π) (image coordinates: x right, y down)
  bool ambiguous_axis = false;  // no dominant axis: the angle is arbitrary
  double spread = 0;            // RMS distance of the outline's pixels from the centre (whatever the axis)
  cv::Size size;                // of the image it was found in
};

// The part in `edges` whose outer contour is `outer`: the largest region the contour encloses (so
// that outer contour pixels of clutter elsewhere in the image are left out). Throws vp::Error when
// the contour encloses no region of at least `min_area` pixels.
PartShape part_shape(const EdgeMap& edges, const Contour& outer, double min_area = 200);

// Adds to `shape.edges` the edges inside its region that the photo shows but a global threshold
// missed: Canny again, inside the region only, with thresholds from the region's own gradients
// (a white part on a light table has faint inner edges, which the drawing does have). `image` is
// the photo the edges came from (8-bit, 1 or 3 channels).
void add_inner_edges(PartShape& shape, const cv::Mat& image);

// The part a manual's line drawing shows (dark lines on light): its lines as edges, their outer
// contour by ray casting. Throws vp::Error (naming no file: the caller does) when the drawing has no
// closed outline.
PartShape drawing_shape(const cv::Mat& gray, int ink_threshold);

}  // namespace vp::detect
