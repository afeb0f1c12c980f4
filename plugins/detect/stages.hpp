#pragma once
// The detect plugin's stages; each source file registers its own.
#include <vp/vision/contour.hpp>
#include <vp/vision/edge_map.hpp>
#include <vp/vp.hpp>

#include "part_detection.hpp"
#include "part_templates.hpp"

namespace vp::detect {

void register_templates(Registrar& r);
void register_parts(Registrar& r);
void register_draw(Registrar& r);

}  // namespace vp::detect
