#pragma once
// The render plugin's stages; each source file registers its own.
#include <vp/vp.hpp>

#include "mesh_payload.hpp"

namespace vp::render {

void register_mesh_folder(Registrar& r);
void register_views(Registrar& r);
void register_view_sphere(Registrar& r);

}  // namespace vp::render
