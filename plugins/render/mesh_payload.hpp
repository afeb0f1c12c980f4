#pragma once
// vp.Mesh: a part's surface, read from a file, as the render stages take it.
#include <vp/payload.hpp>

#include "mesh.hpp"

namespace vp::render {

inline void to_json(const Mesh& m, JsonWriter& out) {
  out.begin_object();
  out.field("name", m.name);
  out.field("triangles", static_cast<std::int64_t>(m.triangles ? m.triangles->GetNumberOfPolys() : 0));
  out.field("radius", m.radius);
  out.end_object();
}

}  // namespace vp::render

VP_PAYLOAD_TYPE(vp::render::Mesh, "vp.Mesh",
                "A triangle mesh (from an OBJ, PLY or STL file) with its bounding sphere, for rendering");
