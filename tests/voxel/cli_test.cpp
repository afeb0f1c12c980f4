// pipelines/visual_hull.yaml from the command line on a synthetic rig (a sphere seen by 10
// cameras, the cameras in a YAML file): the hull's box and PLY files; and the errors a user meets.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "support/cli.hpp"
#include "synthetic_rig.hpp"

namespace vp::test {
namespace {

using ::testing::HasSubstr;

const cv::Size kSize(200, 150);

// Writes the rig's views of a sphere of 0.5 at the origin (white on black, obj_0.png .. obj_9.png:
// one object's views by the pipeline's default grouping) and its cameras.yaml; returns the cameras.
std::vector<Camera> write_rig(const fs::path& dir) {
  fs::create_directories(dir / "views");
  std::vector<Camera> cams = ring(8, 3, 0.8, kSize, 190, 2);
  for (std::size_t i = 0; i < cams.size(); ++i) {
    cams[i].view = "obj_" + std::to_string(i);
    cv::imwrite((dir / "views" / (cams[i].view + ".png")).string(), sphere_silhouette(cams[i], kSize, {0, 0, 0}, 0.5));
  }
  std::ofstream yaml(dir / "cameras.yaml");
  write_cameras_yaml(yaml, cams);
  return cams;
}

TEST(VisualHullCli, ASphereSeenByTenCamerasGivesItsBoxAndSurface) {
  Scratch dir;
  write_rig(dir.path());
  const Result r =
      vpipe({"run", pipeline_path("visual_hull.yaml"), "-i", (dir / "views").string(), "-o", (dir / "out").string(),
             "--set", "cameras=" + (dir / "cameras.yaml").string(), "--set", "resolution=64", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<nlohmann::json> records = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(records.size(), 1u) << "the views are one object's";
  EXPECT_EQ(records[0]["item"], "obj");
  const nlohmann::json& hull = records[0]["outputs"]["hull"];
  for (int i = 0; i < 3; ++i) {
    // The box holds the sphere, and a little more: the pipeline dilates the silhouettes by 3 pixels
    // net (Middlebury's recipe: 3 px at 3 m and 190 px is 0.05), and a ring of cameras leaves the
    // hull of a sphere a little taller than it.
    EXPECT_LT(hull["bbox_min"][i].get<double>(), -0.49) << hull.dump();
    EXPECT_GT(hull["bbox_min"][i].get<double>(), -0.62) << hull.dump();
    EXPECT_GT(hull["bbox_max"][i].get<double>(), 0.49) << hull.dump();
    EXPECT_LT(hull["bbox_max"][i].get<double>(), 0.62) << hull.dump();
  }
  EXPECT_EQ(hull["reprojection_iou"].size(), 10u);
  EXPECT_GT(hull["mean_reprojection_iou"].get<double>(), 0.9);
  EXPECT_GT(fs::file_size(dir / "out/obj_surface.ply"), 1000u);
  EXPECT_THAT(slurp(dir / "out/obj_surface.ply"), HasSubstr("element face"));
  EXPECT_TRUE(fs::exists(dir / "out/obj_voxels.ply"));
  EXPECT_GT(fs::file_size(dir / "out/obj_grid.vti"), 1000u);
  EXPECT_THAT(slurp(dir / "out/obj_voxels.pcd"), HasSubstr("FIELDS x y z intensity"));
  // The hull drawn over the first view: its red outline hugs the white disc of the sphere.
  const cv::Mat drawn = cv::imread((dir / "out/obj_hull.png").string());
  ASSERT_EQ(drawn.size(), kSize);
  cv::Mat red;
  cv::inRange(drawn, cv::Scalar(0, 0, 200), cv::Scalar(80, 80, 255), red);
  EXPECT_GT(cv::countNonZero(red), 100);
  EXPECT_TRUE(fs::exists(dir / "out/silhouettes/obj/obj_0.png"));
}

TEST(VisualHullCli, AViewWithoutACameraAndABadCameraFileAreNamed) {
  Scratch dir;
  write_rig(dir.path());
  cv::imwrite((dir / "views/obj_10.png").string(), cv::Mat(kSize, CV_8U, cv::Scalar(0)));
  Result r = vpipe({"run", pipeline_path("visual_hull.yaml"), "-i", (dir / "views").string(), "-o",
                    (dir / "out").string(), "--set", "cameras=" + (dir / "cameras.yaml").string(), "--quiet"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(slurp(dir / "out/results.jsonl"), HasSubstr("view 'obj_10'"));
  EXPECT_THAT(slurp(dir / "out/results.jsonl"), HasSubstr("has no camera in"));
  EXPECT_FALSE(fs::exists(dir / "out/obj_surface.ply")) << "no hull file for a failed item";

  std::ofstream(dir / "bad.yaml")
      << "cameras:\n  - {view: obj_0, K: [1, 0, 0, 0, 1, 0, 0, 0, 1], R: [1, 0, 0, 0, 1, 0, 0, 0, -1], t: [0, 0, 1]}\n";
  r = vpipe({"run", pipeline_path("visual_hull.yaml"), "-i", (dir / "views").string(), "-o", (dir / "out2").string(),
             "--set", "cameras=" + (dir / "bad.yaml").string(), "--quiet"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("bad.yaml:2: view 'obj_0': R is a reflection"));

  r = vpipe({"run", pipeline_path("visual_hull.yaml"), "-i", (dir / "views").string(), "-o", (dir / "out3").string(),
             "--set", "cameras=" + (dir / "cameras.yaml").string(), "--set", "box=1 2 3", "--quiet"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("a box is six numbers"));
}

// A view of another size than its camera was calibrated for (its principal point outside it).
TEST(VisualHullCli, AViewOfAnotherSizeThanItsCameraIsNamed) {
  Scratch dir;
  write_rig(dir.path());
  cv::imwrite((dir / "views/obj_3.png").string(), cv::Mat(40, 60, CV_8U, cv::Scalar(0)));
  const Result r = vpipe({"run", pipeline_path("visual_hull.yaml"), "-i", (dir / "views").string(), "-o",
                          (dir / "out").string(), "--set", "cameras=" + (dir / "cameras.yaml").string(), "--quiet"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(slurp(dir / "out/results.jsonl"), HasSubstr("view 'obj_3'"));
  EXPECT_THAT(slurp(dir / "out/results.jsonl"), HasSubstr("is 60x40 but its camera's principal point"));
}

}  // namespace
}  // namespace vp::test
