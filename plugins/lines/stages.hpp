#pragma once
// The lines plugin's stages; each source file registers its own.
#include <vp/vision/edge_map.hpp>
#include <vp/vision/line_set.hpp>
#include <vp/vp.hpp>

namespace vp::lines {

void register_fit(Registrar& r);

}  // namespace vp::lines
