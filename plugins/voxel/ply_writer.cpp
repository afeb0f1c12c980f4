// Example config:
//   sinks:
//     - type: voxel.PlyWriter
//       in: {grid: hull.grid}
//       params: {dir: "${output}", level: 0.5}
//
// Writes each successful item's voxel grid as PLY files a user opens in MeshLab, ParaView or
// Blender: <dir>/<item>_surface.ply (the surface where the grid crosses `level`, VTK's flying
// edges) and <dir>/<item>_voxels.ply (the centres of the voxels above it, a point cloud). Each
// file is written atomically, so an interrupted run leaves no truncated file.
#include "stages.hpp"
#include "surface.hpp"

namespace vp::voxel {

namespace {

class PlyWriter final : public Sink {
 public:
  struct Settings {
    std::string dir;
    double level = 0.5;
    bool points = true;
  };

  static void declare(Contract& c) {
    c.doc(
        "Writes each item's voxel grid as <dir>/<item>_surface.ply (the surface at `level`, flying edges) and "
        "<dir>/<item>_voxels.ply (the centres of the voxels above it), in world units.");
    c.input<VoxelGrid>("grid", "The grid (its first channel)");
    c.required_param("dir", &Settings::dir, "Output folder (created if missing)");
    c.param("level", &Settings::level, 0.5, "The surface's value; voxels above it are written as points");
    c.param("points", &Settings::points, true, "Also write the voxels as a point cloud");
  }

  void open(const Params& p, const RunOptions&) override { s_ = p.settings<Settings>(); }

  void write(const Context& ctx, const ItemReport& report) override {
    if (report.status != ItemStatus::ok) return;
    const VoxelGrid& grid = ctx.in<VoxelGrid>("grid");
    const std::string& key = report.item.key;
    write_ply(grid_surface(grid, s_.level), path_inside(s_.dir, key + "_surface.ply"));
    if (s_.points) write_ply(grid_points(grid, s_.level), path_inside(s_.dir, key + "_voxels.ply"));
  }

 private:
  Settings s_;
};

}  // namespace

void register_ply_writer(Registrar& r) { r.sink<PlyWriter>("voxel.PlyWriter"); }

}  // namespace vp::voxel
