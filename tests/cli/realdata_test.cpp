// The shipped pipelines on real photos from ../shared/data (label realdata).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>

#include "support/cli.hpp"
#include "support/real_data.hpp"

namespace vp::test {
namespace {

TEST(RealData, ThresholdStatsOnRealPhotos) {
  REQUIRE_DATA("opencv/box.png");
  REQUIRE_DATA("middlebury/dinoSparseRing");
  Scratch dir;
  fs::create_directories(dir / "in");
  std::vector<fs::path> photos{data_dir() / "opencv/box.png", data_dir() / "opencv/box_in_scene.png"};
  for (const auto& e : fs::directory_iterator(data_dir() / "middlebury/dinoSparseRing")) {
    if (e.path().extension() == ".png") photos.push_back(e.path());
  }
  for (const fs::path& p : photos) fs::create_symlink(p, dir / "in" / p.filename());  // referenced, never copied

  Result r = vpipe({"run", pipeline_path("threshold_stats.yaml"), "-i", (dir / "in").string(), "-o",
                    (dir / "out").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<nlohmann::json> records = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(records.size(), photos.size());
  for (const nlohmann::json& rec : records) {
    ASSERT_EQ(rec["status"], "ok") << rec.dump();
    cv::Mat photo = cv::imread(rec["views"][0].get<std::string>());
    EXPECT_EQ(rec["outputs"]["image"]["width"], photo.cols);
    EXPECT_EQ(rec["outputs"]["image"]["height"], photo.rows);
    double fraction = rec["outputs"]["mask"]["nonzero_fraction"];
    EXPECT_GT(fraction, 0.0) << rec["item"];
    EXPECT_LT(fraction, 1.0) << rec["item"];
  }
  // The dinosaur is lit on black: Otsu's inverted mask keeps the dark background, most of the frame.
  for (const nlohmann::json& rec : records) {
    if (rec["item"].get<std::string>().rfind("dinoSR", 0) == 0) {
      EXPECT_GT(rec["outputs"]["mask"]["nonzero_fraction"].get<double>(), 0.5) << rec["item"];
    }
  }
}

}  // namespace
}  // namespace vp::test
