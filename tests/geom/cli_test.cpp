// pipelines/homography.yaml from the command line on generated images: a warped copy of the
// reference is found, and each bad input fails its item with a message while the run goes on.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/cli.hpp"
#include "written_homography.hpp"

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
  const Homography found = written_homography(h);
  for (const cv::Point2d c : {cv::Point2d(0, 0), cv::Point2d(300, 0), cv::Point2d(300, 220), cv::Point2d(0, 220)}) {
    const cv::Vec3d want = truth * cv::Vec3d(c.x, c.y, 1);
    const cv::Point2d got = apply(found, c);
    EXPECT_NEAR(got.x, want[0] / want[2], 1.5) << "corner " << c;
    EXPECT_NEAR(got.y, want[1] / want[2], 1.5) << "corner " << c;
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

// geom.QuadrantHomography through the CLI: a part's outline seen from another view, its ray-cast
// contour turned back onto the template's; the warped contour lands on the template's outline.
TEST(GeomCli, TheQuadrantHomographyTurnsAViewBackOntoTheTemplate) {
  Scratch dir;
  fs::create_directories(dir / "in");
  const std::vector<cv::Point> part = {{90, 120}, {330, 95}, {350, 230}, {110, 270}};
  auto drawing = [](const std::vector<cv::Point>& outline) {
    cv::Mat image(400, 480, CV_8UC1, cv::Scalar(255));
    cv::polylines(image, outline, true, cv::Scalar(0), 2);
    return image;
  };
  cv::imwrite((dir / "template.png").string(), drawing(part));
  const cv::Matx33d view(0.95, 0.08, 15, -0.06, 1.02, 10, 0.0002, -0.0001, 1);
  std::vector<cv::Point> seen;
  for (const cv::Point& p : part) {
    const cv::Vec3d q = view * cv::Vec3d(p.x, p.y, 1);
    seen.emplace_back(cvRound(q[0] / q[2]), cvRound(q[1] / q[2]));
  }
  cv::imwrite((dir / "in/view.png").string(), drawing(seen));
  std::ofstream(dir / "turn.yaml") << R"(vpipe: 1
name: turn
source: {type: io.ImageFolder, params: {dir: "${input}", mode: grayscale}}
stages:
  - {id: drawing, type: io.ImageFile, params: {path: ")" +
                                          (dir / "template.png").string() + R"(", mode: grayscale}}
  - {id: template_edges, type: edges.FromLineArt, in: {image: drawing.image}}
  - {id: template_contour, type: contour.RayCast, in: {edges: template_edges.edges}}
  - {id: edges, type: edges.FromLineArt, in: {image: source.image}}
  - {id: contour, type: contour.RayCast, in: {edges: edges.edges}}
  - {id: turn, type: geom.QuadrantHomography, in: {contour: contour.contour, reference: template_contour.contour}}
sinks:
  - {type: io.JsonLines, in: {homography: turn.homography, warped: turn.warped}, params: {path: "${output}/results.jsonl"}}
)";
  const Result r = vpipe(
      {"run", (dir / "turn.yaml").string(), "-i", (dir / "in").string(), "-o", (dir / "out").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json record = read_jsonl(dir / "out/results.jsonl").at(0);
  const nlohmann::json& h = record["outputs"]["homography"];
  ASSERT_EQ(h["method"], "quadrant corners") << record.dump();
  const Homography turn = written_homography(h);
  for (std::size_t k = 0; k < part.size(); ++k) {
    const cv::Point2d back = apply(turn, cv::Point2d(seen[k]));
    EXPECT_NEAR(back.x, part[k].x, 3.0) << "vertex " << k;
    EXPECT_NEAR(back.y, part[k].y, 3.0) << "vertex " << k;
  }
  EXPECT_GT(record["outputs"]["warped"]["points"].get<int>(), 600) << "the warped contour, in the template's image";
  EXPECT_EQ(record["outputs"]["warped"]["width"], 480);
}

}  // namespace
}  // namespace vp::test
