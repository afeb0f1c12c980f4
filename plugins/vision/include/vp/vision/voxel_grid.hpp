#pragma once
// vp.VoxelGrid: features of several views pooled in one canonical 3D grid (paper 001's
// back-projection). Voxel (x, y, z) has its centre at origin + voxel·(x, y, z) in world units;
// its `channels` values are stored together, voxels x-fastest then y then z. `seen` counts the
// views that saw each voxel (it projected inside the view's image, in front of the camera): a
// voxel no view sees holds 0 in every channel and seen 0 — never an infinity.
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>
#include <vp/payload.hpp>

namespace vp {

struct VoxelGrid {
  cv::Vec3d origin;  // the centre of voxel (0, 0, 0)
  double voxel = 1;  // edge length, world units
  std::array<int, 3> size{0, 0, 0};
  int channels = 1;
  std::vector<float> values;        // size[0]·size[1]·size[2]·channels
  std::vector<std::uint16_t> seen;  // per voxel: how many views saw it

  [[nodiscard]] std::size_t count() const {
    return static_cast<std::size_t>(size[0]) * static_cast<std::size_t>(size[1]) * static_cast<std::size_t>(size[2]);
  }
  [[nodiscard]] std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * static_cast<std::size_t>(size[1]) + static_cast<std::size_t>(y)) *
               static_cast<std::size_t>(size[0]) +
           static_cast<std::size_t>(x);
  }
  [[nodiscard]] cv::Vec3d centre(int x, int y, int z) const { return origin + voxel * cv::Vec3d(x, y, z); }
  [[nodiscard]] float value(std::size_t voxel_index, int channel = 0) const {
    return values[voxel_index * static_cast<std::size_t>(channels) + static_cast<std::size_t>(channel)];
  }
};

inline void to_json(const VoxelGrid& g, JsonWriter& out) {
  out.begin_object();
  out.key("size");
  out.begin_array();
  for (int n : g.size) out.value(n);
  out.end_array();
  out.field("voxel", g.voxel);
  out.key("origin");
  out.begin_array();
  for (int i = 0; i < 3; ++i) out.value(g.origin[i]);
  out.end_array();
  out.field("channels", g.channels);
  std::int64_t unseen = 0;
  for (std::uint16_t s : g.seen) unseen += s == 0;
  out.field("unseen", unseen);
  out.end_object();
}

}  // namespace vp

VP_PAYLOAD_TYPE(vp::VoxelGrid, "vp.VoxelGrid",
                "A 3D grid of per-voxel features pooled over views, with how many views saw each voxel");
