#include "stages.hpp"

VP_PLUGIN("geom", "0.1.0",
          "Homographies (from local features, and from a contour's quadrant corners: paper 000) and rigid poses from "
          "3D-3D correspondences (paper 001)",
          registrar) {
  registrar.type<vp::Homography>();
  vp::geom::register_feature_homography(registrar);
  vp::geom::register_quadrant_homography(registrar);
  vp::geom::register_draw_homography(registrar);
  registrar.type<vp::PointPairs>();
  registrar.type<vp::RigidPose>();
  vp::geom::register_point_pairs_file(registrar);
  vp::geom::register_rigid_ransac(registrar);
}
