#pragma once
// The image plugin's stages; each source file registers its own.
#include <string>
#include <vp/vp.hpp>

namespace vp::image {

void register_grayscale(Registrar& r);
void register_gaussian_blur(Registrar& r);
void register_resize(Registrar& r);
void register_threshold(Registrar& r);
void register_stats(Registrar& r);
void register_cut_out(Registrar& r);
void register_morphology(Registrar& r);

}  // namespace vp::image
