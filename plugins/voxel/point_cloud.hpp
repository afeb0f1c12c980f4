#pragma once
// A voxel grid's occupied voxels as a PCL point cloud, for PCL's tools and registration.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <filesystem>
#include <vp/vision/voxel_grid.hpp>

namespace vp::voxel {

// The centres of the voxels whose channel `channel` exceeds `level`, in world units, each with its
// value as the intensity.
pcl::PointCloud<pcl::PointXYZI> grid_cloud(const VoxelGrid& grid, double level = 0.5, int channel = 0);

// Writes the cloud as a binary PCD file, atomically (a hidden file beside it, renamed over it).
// Throws vp::Error naming the file.
void write_pcd(const pcl::PointCloud<pcl::PointXYZI>& cloud, const std::filesystem::path& path);

}  // namespace vp::voxel
