// BOP LM-O (real data): each model, projected with its ground-truth pose through the frame's
// camera (io's readers and vp::Camera's projection), lands on the box BOP computed for it.
#include <gtest/gtest.h>

#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <cstdio>
#include <map>

#include "cameras_file.hpp"
#include "support/real_data.hpp"

namespace vp::io {
namespace {

// BOP's bbox_obj: [x, y, width, height] of the model's projected vertices (floored, as BOP's
// toolkit does) for each frame's objects, in the order of scene_gt.json.
std::map<std::string, std::vector<cv::Vec4i>> boxes_of(const std::filesystem::path& info) {
  std::map<std::string, std::vector<cv::Vec4i>> out;
  cv::FileStorage fs(info.string(), cv::FileStorage::READ | cv::FileStorage::FORMAT_JSON);
  for (const cv::FileNode& frame : fs.root()) {
    char view[32];
    std::snprintf(view, sizeof view, "%06d", std::stoi(frame.name()));
    for (const cv::FileNode& object : frame) {
      std::vector<int> box;
      object["bbox_obj"] >> box;
      out[view].push_back({box[0], box[1], box[2], box[3]});
    }
  }
  return out;
}

TEST(LmoProjection, EachModelAtItsGroundTruthPoseLandsOnItsBox) {
  REQUIRE_DATA("lmo/test/000002/scene_gt.json");
  const auto scene = test::data_dir() / "lmo/test/000002";
  const Cameras cameras = read_cameras(scene / "scene_camera.json");
  const std::vector<ObjectPose> poses = read_object_poses(scene / "scene_gt.json");
  const auto boxes = boxes_of(scene / "scene_gt_info.json");
  std::map<std::string, int> index;  // the next object of each frame
  int checked = 0;
  double worst = 0;
  for (const ObjectPose& pose : poses) {
    const cv::Vec4i box = boxes.at(pose.view).at(static_cast<std::size_t>(index[pose.view]++));
    char model[64];
    std::snprintf(model, sizeof model, "lmo/models/obj_%06d.ply", pose.object);
    if (!std::filesystem::exists(test::data_dir() / model)) continue;  // the data ships four of the eight models
    auto reader = vtkSmartPointer<vtkPLYReader>::New();
    reader->SetFileName((test::data_dir() / model).c_str());
    reader->Update();
    vtkPoints* points = reader->GetOutput()->GetPoints();
    ASSERT_NE(points, nullptr) << model;
    Camera c = *cameras.find(pose.view);  // a fixed camera: the world is its frame
    c.R = pose.R;
    c.t = pose.t;
    const cv::Matx34d P = c.projection();
    double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
      double X[3];
      points->GetPoint(i, X);
      const cv::Vec3d p = P * cv::Vec4d(X[0], X[1], X[2], 1);
      for (int k = 0; k < 2; ++k) {
        lo[k] = std::min(lo[k], p[k] / p[2]);
        hi[k] = std::max(hi[k], p[k] / p[2]);
      }
    }
    const std::string what = pose.view + " object " + std::to_string(pose.object);
    EXPECT_NEAR(lo[0], box[0], 2) << what;
    EXPECT_NEAR(lo[1], box[1], 2) << what;
    EXPECT_NEAR(hi[0] - lo[0], box[2], 2) << what;
    EXPECT_NEAR(hi[1] - lo[1], box[3], 2) << what;
    for (double d : {lo[0] - box[0], lo[1] - box[1], hi[0] - lo[0] - box[2], hi[1] - lo[1] - box[3]}) {
      worst = std::max(worst, std::abs(d));
    }
    ++checked;
  }
  std::printf("%d models projected onto their ground-truth boxes, within %.2f px\n", checked, worst);
  EXPECT_GE(checked, 16);
}

}  // namespace
}  // namespace vp::io
