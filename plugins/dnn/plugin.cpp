#include "stages.hpp"

VP_PLUGIN("dnn", "0.1.0", "Feature maps from the user's ONNX networks, through OpenCV's dnn module", registrar) {
  vp::dnn::register_feature(registrar);
}
