#pragma once
// The contour plugin's stages; each source file registers its own.
#include <vp/vision/contour.hpp>
#include <vp/vision/edge_map.hpp>
#include <vp/vp.hpp>

namespace vp::contour {

void register_ray_cast(Registrar& r);
void register_draw(Registrar& r);

}  // namespace vp::contour
