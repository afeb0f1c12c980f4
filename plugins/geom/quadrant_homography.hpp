#pragma once
// The homography that turns a query contour towards a template's view (paper 000, section III-B):
// from the four quadrant corner pairs, or, when those or their H are degenerate, the similarity
// that aligns the two shapes' centres, axes and sizes.
#include <opencv2/core.hpp>
#include <vp/vision/contour.hpp>
#include <vp/vision/homography.hpp>

#include "homography_checks.hpp"
#include "quadrant_points.hpp"

namespace vp::geom {

struct QuadrantSettings {
  CornerSettings corners;
  HomographyLimits limits;
};

// H from `from`'s pixels onto `to`'s. method "quadrant corners", or "similarity" with `fallback`
// naming why the corners' H was not used. Throws vp::Error for a contour of fewer than 2 points.
Homography quadrant_homography(const Contour& from, const Contour& to, const QuadrantSettings& settings);

}  // namespace vp::geom
