#pragma once
// The fdcm plugin's stages; each source file registers its own.
#include <vp/vision/contour.hpp>
#include <vp/vision/detections.hpp>
#include <vp/vision/edge_map.hpp>
#include <vp/vision/line_set.hpp>
#include <vp/vision/template_set.hpp>
#include <vp/vp.hpp>

#include "field_payload.hpp"

namespace vp::fdcm {

void register_templates(Registrar& r);
void register_templates_from_lines(Registrar& r);
void register_field(Registrar& r);
void register_match(Registrar& r);
void register_draw(Registrar& r);
void register_segment_file_writer(Registrar& r);

}  // namespace vp::fdcm
