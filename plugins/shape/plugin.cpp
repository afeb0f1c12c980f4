#include "stages.hpp"

VP_PLUGIN("shape", "0.1.0", "Shape orientation and normalisation of contours to a template's frame", registrar) {
  vp::shape::register_orientation(registrar);
  vp::shape::register_normalize(registrar);
}
