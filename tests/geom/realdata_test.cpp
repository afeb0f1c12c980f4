// pipelines/homography.yaml on the OpenCV sample pair (label realdata): box.png found in
// box_in_scene.png, against the project's own labels of points visible in both
// (data/box_in_scene_points.yaml).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "support/cli.hpp"
#include "support/real_data.hpp"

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
  ASSERT_EQ(h["H"].size(), 9u) << records[0].dump();
  std::vector<double> H;
  for (const auto& v : h["H"]) H.push_back(v.get<double>());
  EXPECT_GE(h["inliers"].get<int>(), 12);
  EXPECT_TRUE(fs::exists(dir / "out/overlays/box_in_scene_homography.png"));

  const YAML::Node labels = YAML::LoadFile(VP_SOURCE_DIR "/tests/geom/data/box_in_scene_points.yaml");
  double worst = 0;
  for (const YAML::Node& p : labels["points"]) {
    const double x = p["reference"][0].as<double>(), y = p["reference"][1].as<double>();
    const double w = H[6] * x + H[7] * y + H[8];
    const double u = (H[0] * x + H[1] * y + H[2]) / w, v = (H[3] * x + H[4] * y + H[5]) / w;
    const double error = std::hypot(u - p["scene"][0].as<double>(), v - p["scene"][1].as<double>());
    EXPECT_LE(error, 3.0) << p["name"].as<std::string>() << " lands at (" << u << ", " << v << ")";
    worst = std::max(worst, error);
  }
  std::printf("box in scene: %s, %d inliers, worst labelled point %.2f px\n", h["method"].get<std::string>().c_str(),
              h["inliers"].get<int>(), worst);
}

}  // namespace
}  // namespace vp::test
