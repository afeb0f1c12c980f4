#include "stages.hpp"

VP_PLUGIN("image", "0.1.0",
          "Basic image stages: grayscale, Gaussian blur, resize, threshold, morphology, statistics, cut-out by a mask",
          registrar) {
  vp::image::register_grayscale(registrar);
  vp::image::register_gaussian_blur(registrar);
  vp::image::register_resize(registrar);
  vp::image::register_threshold(registrar);
  vp::image::register_stats(registrar);
  vp::image::register_cut_out(registrar);
  vp::image::register_morphology(registrar);
}
