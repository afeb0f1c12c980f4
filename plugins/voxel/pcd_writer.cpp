// Example config:
//   sinks:
//     - type: voxel.PcdWriter
//       in: {grid: hull.grid}
//       params: {dir: "${output}", level: 0.5}
//
// Writes each successful item's occupied voxels as a PCL point cloud, <dir>/<item>_voxels.pcd
// (binary; x, y, z in world units and the voxel's value as intensity), for PCL's tools and
// registration. Atomic, so an interrupted run leaves no truncated file.
#include "point_cloud.hpp"
#include "stages.hpp"

namespace vp::voxel {

namespace {

class PcdWriter final : public Sink {
 public:
  struct Settings {
    std::string dir;
    double level = 0.5;
  };

  static void declare(Contract& c) {
    c.doc(
        "Writes each item's voxels above `level` as <dir>/<item>_voxels.pcd, a binary PCL point cloud (x y z in "
        "world units, the voxel's value as intensity).");
    c.input<VoxelGrid>("grid", "The grid (its first channel)");
    c.required_param("dir", &Settings::dir, "Output folder (created if missing)");
    c.param("level", &Settings::level, 0.5, "Voxels above it are written");
  }

  void open(const Params& p, const RunOptions&) override { s_ = p.settings<Settings>(); }

  void write(const Context& ctx, const ItemReport& report) override {
    if (report.status != ItemStatus::ok) return;
    write_pcd(grid_cloud(ctx.in<VoxelGrid>("grid"), s_.level), path_inside(s_.dir, report.item.key + "_voxels.pcd"));
  }

 private:
  Settings s_;
};

}  // namespace

void register_pcd_writer(Registrar& r) { r.sink<PcdWriter>("voxel.PcdWriter"); }

}  // namespace vp::voxel
