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

// The STEFAN manual's labelled regions cut out of their pages: for each label, image.CutOut on
// its page and colour-coded mask gives a crop holding the label's bounding box, and its area.
TEST(RealData, ManualPartsAreCutOutOfTheirPagesByTheirMasks) {
  REQUIRE_DATA("ikea/Chair/stefan/labels.json");
  const fs::path stefan = data_dir() / "ikea/Chair/stefan";
  const nlohmann::json labels = nlohmann::json::parse(slurp(stefan / "labels.json"));
  ASSERT_FALSE(labels.empty());
  Scratch dir;
  fs::create_directories(dir / "in");
  cv::imwrite((dir / "in/item.png").string(), cv::Mat(4, 4, CV_8UC1, cv::Scalar(0)));  // one item: the stages run once
  int checked = 0;
  for (const nlohmann::json& label : labels) {
    const std::string hex = label["hex"];
    std::ofstream(dir / "cut.yaml") << R"(vpipe: 1
name: cut
source: {type: io.ImageFolder, params: {dir: "${input}"}}
stages:
  - {id: page, type: io.ImageFile, params: {path: ")" +
                                           (stefan / label["page"].get<std::string>()).string() +
                                           R"(", mode: grayscale}}
  - {id: regions, type: io.ImageFile, params: {path: ")" +
                                           (stefan / label["mask"].get<std::string>()).string() + R"(", mode: color}}
  - {id: drawing, type: image.CutOut, in: {image: page.image, mask: regions.image}, params: {colour: ")" +
                                           hex + R"(", margin: 0}}
sinks:
  - {type: io.JsonLines, in: {region: drawing.region}, params: {path: "${output}/results.jsonl"}}
)";
    fs::remove_all(dir / "out");
    const Result r = vpipe(
        {"run", (dir / "cut.yaml").string(), "-i", (dir / "in").string(), "-o", (dir / "out").string(), "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << hex << ": " << r.err;
    const nlohmann::json region = read_jsonl(dir / "out/results.jsonl").at(0)["outputs"]["region"];
    // The crop holds the label's box (one label's box, step 1's 00FF4A, leaves out 54 rows of its
    // own region: its area counts them) and the region's pixels are the label's area.
    const nlohmann::json& box = label["bbox"];
    const cv::Rect crop(region["x"].get<int>(), region["y"].get<int>(), region["width"].get<int>(),
                        region["height"].get<int>());
    const cv::Rect labelled(box[0].get<int>(), box[1].get<int>(), box[2].get<int>(), box[3].get<int>());
    EXPECT_EQ((crop & labelled).area(), labelled.area()) << hex << ": " << crop << " holds " << labelled;
    EXPECT_LE(crop.area(), 1.6 * labelled.area()) << hex;
    EXPECT_NEAR(region["pixels"].get<double>(), label["area"].get<double>(), 0.02 * label["area"].get<double>()) << hex;
    ++checked;
  }
  std::printf("%d labelled regions cut out of their pages\n", checked);
}

}  // namespace
}  // namespace vp::test
