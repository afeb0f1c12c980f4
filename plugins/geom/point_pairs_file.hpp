#pragma once
// Reading 3D–3D correspondences from a text file: one pair per line, "x y z X Y Z" (the model
// point, then where it is in the world), separated by spaces, tabs or commas; blank lines and
// lines starting with # are skipped.
#include <filesystem>
#include <vp/vision/rigid_pose.hpp>

namespace vp::geom {

// Throws vp::Error naming the file and line for a missing or oversized file, a line that is not six
// finite numbers, or a file without any pair.
PointPairs read_point_pairs(const std::filesystem::path& file);

}  // namespace vp::geom
