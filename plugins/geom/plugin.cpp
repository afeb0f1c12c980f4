#include "stages.hpp"

VP_PLUGIN("geom", "0.1.0", "Homographies: from local features, and from a contour's quadrant corners (paper 000)",
          registrar) {
  registrar.type<vp::Homography>();
  vp::geom::register_feature_homography(registrar);
  vp::geom::register_quadrant_homography(registrar);
  vp::geom::register_draw_homography(registrar);
}
