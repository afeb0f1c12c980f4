#pragma once
// A part's voxels on a grid: the voxel centres inside its closed surface (VTK's polygonal-data
// stencil), and the voxels its surface passes through, so that a part thinner than a voxel still
// has some.
#include <cstdint>
#include <vector>

#include "back_project.hpp"
#include "mesh.hpp"

namespace vp::assembly {

// Indices into the grid (VoxelGrid::index order), ascending.
std::vector<std::uint32_t> part_voxels(const render::Mesh& part, const voxel::GridSpec& grid);

}  // namespace vp::assembly
