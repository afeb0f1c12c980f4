#pragma once
// Surfaces, clouds and volumes of a voxel grid, for files a user opens in MeshLab, ParaView or
// Blender.
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <filesystem>
#include <vp/vision/voxel_grid.hpp>

namespace vp::voxel {

// The surface where channel `channel` crosses `level` (VTK's flying edges over the grid, padded by
// one voxel so that a shape touching the grid's faces is closed), in world units. Throws vp::Error
// when the grid is empty or nothing crosses the level.
vtkSmartPointer<vtkPolyData> grid_surface(const VoxelGrid& grid, double level = 0.5, int channel = 0);

// The centres of the voxels whose channel `channel` exceeds `level`, as vertices (a point cloud).
vtkSmartPointer<vtkPolyData> grid_points(const VoxelGrid& grid, double level = 0.5, int channel = 0);

// Writes `data` as a binary PLY file, atomically (a temporary file beside it, renamed over it).
// Throws vp::Error naming the file.
void write_ply(vtkPolyData* data, const std::filesystem::path& path);

// Writes the whole grid as VTK image data (.vti, ParaView's volume format): its channels as the
// point array "feature" (one component per channel) and the views that saw each voxel as "seen",
// at the voxels' centres in world units; atomically, as write_ply. Throws vp::Error naming the file.
void write_vti(const VoxelGrid& grid, const std::filesystem::path& path);

}  // namespace vp::voxel
