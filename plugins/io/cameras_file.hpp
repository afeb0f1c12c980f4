#pragma once
// Reading a rig's cameras (vp.Cameras) from the files multi-view data sets ship:
//   Middlebury `*_par.txt` — a count, then per view "name.png k11..k33 r11..r33 t1 t2 t3";
//   BOP `scene_camera.json` — per frame cam_K and, where the camera moves, cam_R_w2c and
//     cam_t_w2c (millimetres; a fixed camera is the world frame); views are named by the frame's
//     image stem ("000003");
//   YAML — cameras: [{view: NAME, K: [9], R: [9], t: [3]}], R and K row-major.
// Every camera is checked: K upper triangular with positive focal lengths and K33 = 1, R a
// rotation (orthonormal, determinant +1, to 1e-2; then made exactly one), t finite, each view
// named once. Errors name the file, the line and the view.
#include <filesystem>
#include <vp/vision/cameras.hpp>

namespace vp::io {

enum class CameraFormat { automatic, middlebury, bop, yaml };

// Throws vp::Error naming the file (and line and view) for a file that is missing, too large,
// malformed or holds an invalid camera. `automatic`: by the extension — `.txt` Middlebury
// (`*_par.txt`), `.json` BOP, `.yaml`/`.yml` YAML.
Cameras read_cameras(const std::filesystem::path& file, CameraFormat format = CameraFormat::automatic);

// Why `camera` is not a valid camera, or empty.
std::string camera_problem(const Camera& camera);

// One object's ground-truth pose in one frame, from BOP's `scene_gt.json`: model points X are at
// R·X + t in the frame's camera (millimetres, as the models).
struct ObjectPose {
  std::string view;  // the frame's image stem ("000003")
  int object = 0;    // obj_id: the model is models/obj_<object, 6 digits>.ply
  cv::Matx33d R = cv::Matx33d::eye();
  cv::Vec3d t;
};

// Every object pose of a `scene_gt.json`, by frame then by its order in the file. Throws vp::Error
// naming the file, line and frame for a missing, oversized or malformed file, a non-positive
// obj_id, or an R that is not a rotation.
std::vector<ObjectPose> read_object_poses(const std::filesystem::path& file);

}  // namespace vp::io
