#include "stages.hpp"

VP_PLUGIN("fdcm", "0.1.0", "Fast directional chamfer matching of line templates (Liu et al., CVPR 2010)", registrar) {
  registrar.type<vp::TemplateSet>();
  registrar.type<vp::Detections>();
  registrar.type<vp::fdcm::QueryField>();
  vp::fdcm::register_templates(registrar);
  vp::fdcm::register_templates_from_lines(registrar);
  vp::fdcm::register_field(registrar);
  vp::fdcm::register_match(registrar);
  vp::fdcm::register_draw(registrar);
  vp::fdcm::register_segment_file_writer(registrar);
}
