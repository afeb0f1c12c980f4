#pragma once
// Which parts touch: the contact edges of the assembly graph, from the parts' surfaces.
#include <utility>
#include <vector>

#include "mesh.hpp"

namespace vp::assembly {

// The pairs (a < b) whose surfaces come within `epsilon`: a point of one part's surface (its
// vertices, and samples spaced about epsilon/2 over its triangles, at most 64 x 64 per triangle)
// lies within epsilon of the other's surface (VTK's cell locator: the exact distance to its
// triangles). Only pairs whose boxes are within epsilon are examined. Throws vp::Error for an
// epsilon that is not positive.
std::vector<std::pair<int, int>> find_contacts(const std::vector<const render::Mesh*>& parts, double epsilon);

}  // namespace vp::assembly
