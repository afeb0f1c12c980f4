#include "stages.hpp"

VP_PLUGIN("contour", "0.1.0", "Outer contours of edge maps by ray casting, and their drawings", registrar) {
  registrar.type<vp::Contour>();
  vp::contour::register_ray_cast(registrar);
  vp::contour::register_draw(registrar);
}
