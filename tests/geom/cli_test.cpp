// pipelines/homography.yaml from the command line on generated images: a warped copy of the
// reference is found, and each bad input fails its item with a message while the run goes on.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/cli.hpp"

namespace vp::test {
namespace {

using ::testing::HasSubstr;

// A deterministic texture with corners and blobs for the features to find.
cv::Mat texture(cv::Size size) {
  cv::RNG rng(11);
  cv::Mat image(size, CV_8U, cv::Scalar(120));
  for (int i = 0; i < 120; ++i) {
    const cv::Point a(rng.uniform(0, size.width), rng.uniform(0, size.height));
    cv::rectangle(image, a, a + cv::Point(rng.uniform(4, 30), rng.uniform(4, 30)), rng.uniform(0, 256), -1);
    cv::circle(image, cv::Point(rng.uniform(0, size.width), rng.uniform(0, size.height)), rng.uniform(3, 15),
               rng.uniform(0, 256), -1, cv::LINE_AA);
  }
  return image;
}

TEST(GeomCli, TheReferenceIsFoundAndBadQueriesFailTheirItemsOnly) {
  Scratch dir;
  fs::create_directories(dir / "in");
  const cv::Mat reference = texture({300, 220});
  cv::imwrite((dir / "reference.png").string(), reference);
  const cv::Matx33d truth(0.8, -0.2, 70, 0.15, 0.85, 40, 0.0002, -0.0001, 1);
  cv::Mat warped;
  cv::warpPerspective(reference, warped, truth, {420, 360}, cv::INTER_LINEAR, cv::BORDER_CONSTANT, 60);
  cv::imwrite((dir / "in/a_warped.png").string(), warped);
  cv::imwrite((dir / "in/b_flat.png").string(), cv::Mat(200, 200, CV_8U, cv::Scalar(128)));
  std::ofstream(dir / "in/c_corrupt.png") << "not a png";

  const Result r = vpipe({"run", pipeline_path("homography.yaml"), "-i", (dir / "in").string(), "-o",
                          (dir / "out").string(), "--set", "reference=" + (dir / "reference.png").string()});
  EXPECT_NE(r.exit_code, 0) << "items failed: the run says so in its exit code";
  EXPECT_THAT(r.err, HasSubstr("3 items: 1 ok, 2 failed"));
  const std::vector<nlohmann::json> records = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(records.size(), 3u);
  ASSERT_EQ(records[0]["status"], "ok") << records[0].dump();
  const nlohmann::json& h = records[0]["outputs"]["homography"];
  std::vector<double> H;
  for (const auto& v : h["H"]) H.push_back(v.get<double>());
  ASSERT_EQ(H.size(), 9u);
  for (const cv::Point2d c : {cv::Point2d(0, 0), cv::Point2d(300, 0), cv::Point2d(300, 220), cv::Point2d(0, 220)}) {
    const cv::Vec3d want = truth * cv::Vec3d(c.x, c.y, 1);
    const double w = H[6] * c.x + H[7] * c.y + H[8];
    EXPECT_NEAR((H[0] * c.x + H[1] * c.y + H[2]) / w, want[0] / want[2], 1.5) << "corner " << c;
    EXPECT_NEAR((H[3] * c.x + H[4] * c.y + H[5]) / w, want[1] / want[2], 1.5) << "corner " << c;
  }
  EXPECT_EQ(h["method"], "akaze+magsac");
  EXPECT_TRUE(fs::exists(dir / "out/overlays/a_warped_homography.png"));
  EXPECT_EQ(records[1]["status"], "error");
  EXPECT_THAT(records[1].dump(), HasSubstr("too few matches"));
  EXPECT_THAT(records[1].dump(), HasSubstr("homography"));  // the stage that failed
  EXPECT_EQ(records[2]["status"], "error");
  EXPECT_FALSE(fs::exists(dir / "out/overlays/b_flat_homography.png"));
}

TEST(GeomCli, AMissingReferenceIsAValidationErrorNamingIt) {
  Scratch dir;
  fs::create_directories(dir / "in");
  const Result r = vpipe({"run", pipeline_path("homography.yaml"), "-i", (dir / "in").string(), "-o",
                          (dir / "out").string(), "--set", "reference=" + (dir / "nowhere.png").string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("nowhere.png"));
  EXPECT_FALSE(fs::exists(dir / "out/results.jsonl"));
}

}  // namespace
}  // namespace vp::test
