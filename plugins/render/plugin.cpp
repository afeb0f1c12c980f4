#include "stages.hpp"
#include "view_sphere_payload.hpp"

VP_PLUGIN("render", "0.1.0",
          "Renders meshes with VTK, offscreen: manual-style line drawings, photo-like views and view spheres of "
          "templates (needs an X server)",
          registrar) {
  registrar.type<vp::render::Mesh>();
  registrar.type<vp::render::ViewSphereSource>();
  vp::render::register_mesh_folder(registrar);
  vp::render::register_views(registrar);
  vp::render::register_view_sphere(registrar);
}
