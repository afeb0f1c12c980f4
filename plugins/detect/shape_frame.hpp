#pragma once
// A part shape in a square frame of its own: turned so that its principal axis runs along x,
// scaled by its spread (a bar's length fills a fixed share of the frame), centred — the paper's contour
// "turned to the template's orientation and scaled to about 150 px" (coarse) or 400 px (fine).
// The frame holds the directional distance transform (fdcm's DT3, pixel by pixel) of the shape's
// points, so that another shape's points, mapped into the frame, are costed by lookups: the chamfer cost both ways at
// one shared placement. The transform covers the points' bounding box grown by the truncation only: every pixel beyond
// is τ or more from the shape and costs 1 anyway, and a bar's box is a fifth of the frame (less to build, and to miss
// the cache on).
#include <memory>
#include <opencv2/core.hpp>

#include "field.hpp"
#include "part_shape.hpp"

namespace vp::detect {

struct FrameSettings {
  int size = 150;            // the frame's side, pixels
  double fill = 0.8;         // a bar's length over the side (other shapes span less)
  int channels = 30;         // orientation channels of the field
  double truncation = 0.06;  // τ as a share of the side
  double direction_cost = 0.5;
  int max_points = 300;  // points kept to be costed in other frames (evenly thinned)
};

class ShapeFrame {
 public:
  // `points` are the shape's (its outline or its edges), in its image's coordinates. The field is
  // built into `storage` when given (memory a stage reuses from item to item: a fresh 400 px field
  // is 9.6 MB of pages the kernel must zero), else into a new one.
  ShapeFrame(const PartShape& shape, const OrientedPoints& points, const FrameSettings& settings,
             std::shared_ptr<fdcm::DirectionalCosts> storage = nullptr);

  // The transform's settings for a frame of `settings` (what reused storage must have been made with).
  static fdcm::FieldSettings field_settings(const FrameSettings& settings);

  [[nodiscard]] const cv::Matx33d& from_image() const { return from_image_; }  // image -> frame
  [[nodiscard]] const fdcm::DirectionalCosts& costs() const { return *costs_; }
  [[nodiscard]] cv::Rect costs_box() const { return costs_box_; }         // where the transform lies in the frame
  [[nodiscard]] const OrientedPoints& points() const { return points_; }  // thinned, in frame coordinates
  [[nodiscard]] int size() const { return settings_.size; }
  [[nodiscard]] cv::Point2d centre() const { return {settings_.size / 2.0, settings_.size / 2.0}; }

 private:
  FrameSettings settings_;
  cv::Matx33d from_image_;
  OrientedPoints points_;
  std::shared_ptr<const fdcm::DirectionalCosts> costs_;
  cv::Rect costs_box_;
};

// At most `max_points` of the points, evenly along their list (so evenly along a contour).
OrientedPoints thinned(const OrientedPoints& points, int max_points);

// Points mapped by the homography H, each tangent by H's local linear map there.
OrientedPoints map_points(const OrientedPoints& points, const cv::Matx33d& H);

// The mean truncated directional chamfer distance of `points` (coordinates mapped by M into
// `frame`, their orientations — already in the frame's sense — turned by `turn` radians) to the
// frame's shape, over its truncation: 0 when every point lies on a like-oriented edge, 1 when none
// is within τ. A point mapped outside the transform's box costs 1.
double directional_cost(const OrientedPoints& points, const cv::Matx33d& M, double turn, const ShapeFrame& frame);

}  // namespace vp::detect
