#pragma once
// Whether a homography is a plausible view change of a shape, or degenerate: what the quadrant
// corners' H must pass before it is used (paper 000, Fig. 4), and the feature H a weaker form.
#include <opencv2/core.hpp>
#include <string>

namespace vp::geom {

struct HomographyLimits {
  double max_area_ratio = 4;  // the mapped shape's area against the target's, either way
  double max_anisotropy = 4;  // condition number of H's local linear map: how much it squashes a direction
  double max_distortion = 4;  // largest over smallest local area scale across the shape (perspective)
};

// Why H is no plausible map of the shape inside `from_box` onto one the size of `to_box`, or ""
// when it is: not finite; the horizon crosses the shape; it mirrors the shape (negative
// determinant once w > 0 over it); squashes it (the condition number of its local linear map at
// the box's corners and centre); collapses or blows it up (area ratio); or stretches one side of
// it far more than the other (distortion).
std::string homography_problem(const cv::Matx33d& H, const cv::Rect2d& from_box, const cv::Rect2d& to_box,
                               const HomographyLimits& limits);

// Only what no real view change does: not finite, the horizon through the region, a mirror.
std::string homography_defect(const cv::Matx33d& H, const cv::Rect2d& from_box);

}  // namespace vp::geom
