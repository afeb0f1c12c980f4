#include "point_cloud.hpp"

#include <pcl/io/pcd_io.h>

#include <fstream>
#include <vp/error.hpp>

#include "atomic_file.hpp"

namespace vp::voxel {

pcl::PointCloud<pcl::PointXYZI> grid_cloud(const VoxelGrid& grid, double level, int channel) {
  if (grid.count() == 0) throw Error("the voxel grid is empty");
  if (channel < 0 || channel >= grid.channels) throw Error("the grid has no channel " + std::to_string(channel));
  pcl::PointCloud<pcl::PointXYZI> cloud;
  for (int z = 0; z < grid.size[2]; ++z) {
    for (int y = 0; y < grid.size[1]; ++y) {
      for (int x = 0; x < grid.size[0]; ++x) {
        const float v = grid.value(grid.index(x, y, z), channel);
        if (!(v > level)) continue;
        const cv::Vec3d c = grid.centre(x, y, z);
        pcl::PointXYZI p;
        p.x = static_cast<float>(c[0]);
        p.y = static_cast<float>(c[1]);
        p.z = static_cast<float>(c[2]);
        p.intensity = v;
        cloud.push_back(p);
      }
    }
  }
  return cloud;
}

void write_pcd(const pcl::PointCloud<pcl::PointXYZI>& cloud, const std::filesystem::path& path) {
  write_atomically(path, ".pcd", [&](const std::filesystem::path& partial) {
    try {
      if (!cloud.empty()) return pcl::io::savePCDFileBinary(partial.string(), cloud) == 0;
      // No voxel above the level: a valid file of no points, which PCL's writers refuse to write.
      std::ofstream out(partial);
      out << pcl::PCDWriter::generateHeader(cloud, 0) << "DATA ascii\n";
      return static_cast<bool>(out.flush());
    } catch (const std::exception&) {
      return false;
    }
  });
}

}  // namespace vp::voxel
