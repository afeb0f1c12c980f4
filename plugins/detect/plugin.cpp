#include "stages.hpp"

VP_PLUGIN("detect", "0.1.0",
          "Part detection from manual drawings: two-stage chamfer matching with the quadrant-corner homography "
          "(paper 000, III-B)",
          registrar) {
  registrar.type<vp::detect::PartTemplates>();
  registrar.type<vp::detect::PartDetection>();
  vp::detect::register_templates(registrar);
  vp::detect::register_parts(registrar);
  vp::detect::register_draw(registrar);
}
