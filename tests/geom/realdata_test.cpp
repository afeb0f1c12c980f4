// pipelines/homography.yaml on the OpenCV sample pair (label realdata): box.png found in
// box_in_scene.png, against the project's own labels of points visible in both
// (data/box_in_scene_points.yaml).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "support/cli.hpp"
#include "support/real_data.hpp"
#include "written_homography.hpp"

namespace vp::test {
namespace {

TEST(GeomRealData, HomographyMapsTheBoxOntoTheSceneWithinThreePixelsOfTheLabels) {
  REQUIRE_DATA("opencv/box_in_scene.png");
  Scratch dir;
  fs::create_directories(dir / "in");
  fs::create_symlink(data_dir() / "opencv/box_in_scene.png", dir / "in/box_in_scene.png");  // referenced, never copied
  const Result r =
      vpipe({"run", pipeline_path("homography.yaml"), "-i", (dir / "in").string(), "-o", (dir / "out").string(),
             "--set", "reference=" + (data_dir() / "opencv/box.png").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<nlohmann::json> records = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(records.size(), 1u);
  const nlohmann::json& h = records[0]["outputs"]["homography"];
  const Homography found = written_homography(h);
  EXPECT_GE(h["inliers"].get<int>(), 12);
  EXPECT_TRUE(fs::exists(dir / "out/overlays/box_in_scene_homography.png"));

  const YAML::Node labels = YAML::LoadFile(VP_SOURCE_DIR "/tests/geom/data/box_in_scene_points.yaml");
  double worst = 0;
  for (const YAML::Node& p : labels["points"]) {
    const cv::Point2d lands = apply(found, {p["reference"][0].as<double>(), p["reference"][1].as<double>()});
    const double error = cv::norm(lands - cv::Point2d(p["scene"][0].as<double>(), p["scene"][1].as<double>()));
    EXPECT_LE(error, 3.0) << p["name"].as<std::string>() << " lands at " << lands;
    worst = std::max(worst, error);
  }
  std::printf("box in scene: %s, %d inliers, worst labelled point %.2f px\n", h["method"].get<std::string>().c_str(),
              h["inliers"].get<int>(), worst);
}

}  // namespace
}  // namespace vp::test
