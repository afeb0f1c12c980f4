#pragma once
// The shape plugin's stages; each source file registers its own.
#include <vp/vision/contour.hpp>
#include <vp/vp.hpp>

namespace vp::shape {

void register_orientation(Registrar& r);
void register_normalize(Registrar& r);

}  // namespace vp::shape
