#pragma once
// An assembly's model, as a YAML file lists it: its parts' meshes placed in the assembly's frame,
// the frame's pose in the world, and the contacts between parts — given, or found where two
// parts' surfaces come within contact_epsilon:
//
//   parts:
//     - {name: base, mesh: meshes/base.obj}                    # paths relative to this file
//     - {name: leg_1, mesh: meshes/leg.obj, R: [1, 0, 0, 0, 1, 0, 0, 0, 1], t: [0.1, 0, 0]}
//   contact_epsilon: 0.002          # world units; or, instead, contacts: [[base, leg_1], ...]
//   pose: {R: [9 numbers], t: [3]}  # the assembly frame in the world (default: the world's)
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include <vp/vision/cameras.hpp>
#include <vp/vision/rigid_pose.hpp>

#include "assembly_graph.hpp"
#include "back_project.hpp"
#include "mesh.hpp"

namespace vp::assembly {

struct Part {
  std::string name;
  std::string mesh_file;
  render::Mesh mesh;  // in world coordinates: the part's placement, then the assembly's pose
};

struct AssemblyModel {
  std::string source;
  std::vector<Part> parts;
  AssemblyGraph graph;
  double contact_epsilon = 0;                                         // 0 when the file gave the contacts
  Eigen::Matrix4d world_from_assembly = Eigen::Matrix4d::Identity();  // the file's `pose`

  // The box about every part, world units.
  [[nodiscard]] voxel::Box box() const;
};

// The camera that sees the assembly as the file placed it the way `camera` sees it where `pose`
// (the assembly frame in the world, for one item) places it: K, R·R_m, R·t_m + t, with
// m = pose · (the file's pose)⁻¹. Stages keep their grids where the file put the parts.
Camera seeing_posed(const Camera& camera, const AssemblyModel& model, const RigidPose& pose);

// Throws vp::Error naming the file and line for a file that is missing or malformed, a part
// without a name or mesh, a mesh that does not parse, a pose that is not a rotation, a contact
// naming an unknown part, or neither contacts nor contact_epsilon.
AssemblyModel read_assembly(const std::filesystem::path& file);

}  // namespace vp::assembly
