#include "hull_summary.hpp"
#include "stages.hpp"

VP_PLUGIN(
    "voxel", "0.1.0",
    "Multi-view voxel stages: back-projection of per-view features into a grid, the visual hull, slices, PLY, VTI "
    "and PCD output",
    registrar) {
  registrar.type<vp::VoxelGrid>();
  registrar.type<vp::voxel::HullSummary>();
  vp::voxel::register_back_project(registrar);
  vp::voxel::register_visual_hull(registrar);
  vp::voxel::register_ply_writer(registrar);
  vp::voxel::register_vti_writer(registrar);
  vp::voxel::register_pcd_writer(registrar);
  vp::voxel::register_slice(registrar);
  vp::voxel::register_draw_hull(registrar);
}
