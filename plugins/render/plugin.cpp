#include "stages.hpp"

VP_PLUGIN("render", "0.1.0",
          "Renders meshes with VTK, offscreen: manual-style line drawings and photo-like views (needs an X server)",
          registrar) {
  registrar.type<vp::render::Mesh>();
  vp::render::register_mesh_folder(registrar);
  vp::render::register_views(registrar);
}
