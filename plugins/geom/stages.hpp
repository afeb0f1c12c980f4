#pragma once
// The geom plugin's stages; each source file registers its own.
#include <vp/vision/contour.hpp>
#include <vp/vision/homography.hpp>
#include <vp/vision/rigid_pose.hpp>
#include <vp/vp.hpp>

namespace vp::geom {

void register_feature_homography(Registrar& r);
void register_quadrant_homography(Registrar& r);
void register_draw_homography(Registrar& r);
void register_point_pairs_file(Registrar& r);
void register_rigid_ransac(Registrar& r);

}  // namespace vp::geom
