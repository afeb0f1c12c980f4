#pragma once
// A PLY file's header checked before VTK reads it: VTK 9.1's reader frees garbage, crashing the
// process, on some malformed headers (an element without properties, for one). Only what VTK
// trusts is checked; the body is left to it.
#include <string>

namespace vp::render {

// Why the PLY header of `path` is unsafe to hand to VTK, or "" when it is sound: no "ply" magic, an
// unknown format, an element line without a count or with one beyond the file's size, an element
// without properties, a property of an unknown type, a vertex element without x, y and z, or no
// end_header.
std::string ply_header_problem(const std::string& path);

}  // namespace vp::render
