#pragma once
// The voxel plugin's node types; each source file registers its own.
#include <vp/vision/cameras.hpp>
#include <vp/vision/voxel_grid.hpp>
#include <vp/vp.hpp>

#include "back_project.hpp"
#include "stage_inputs.hpp"

namespace vp::voxel {

void register_back_project(Registrar& r);
void register_visual_hull(Registrar& r);
void register_ply_writer(Registrar& r);
void register_vti_writer(Registrar& r);
void register_pcd_writer(Registrar& r);
void register_slice(Registrar& r);
void register_draw_hull(Registrar& r);

}  // namespace vp::voxel
