#pragma once
// The edges plugin's stages; each source file registers its own.
#include <vp/vision/edge_map.hpp>
#include <vp/vp.hpp>

namespace vp::edges {

void register_canny(Registrar& r);
void register_line_art(Registrar& r);

}  // namespace vp::edges
