// The edges, contour and shape stages through the vpipe CLI: the shipped pipeline on generated
// images, every input layout the issue names (colour, grey, 16-bit, black, empty file) and more
// (alpha, float, double), and a normalisation pipeline. (2-channel images cannot come from a
// file through OpenCV; the kernel tests cover them.)
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/cli.hpp"

namespace vp::test {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;

// A dark frame with a bright ring-shaped plate: the outer contour is the plate's outline, the
// hole's edge is inside it.
cv::Mat plate(int depth = CV_8U, int channels = 3) {
  cv::Mat image(120, 160, CV_8UC1, cv::Scalar(20));
  cv::rectangle(image, cv::Rect(30, 20, 100, 80), cv::Scalar(220), cv::FILLED);
  cv::rectangle(image, cv::Rect(65, 45, 30, 30), cv::Scalar(20), cv::FILLED);
  if (channels == 3) cv::cvtColor(image, image, cv::COLOR_GRAY2BGR);
  if (channels == 4) cv::cvtColor(image, image, cv::COLOR_GRAY2BGRA);
  if (depth == CV_16U) image.convertTo(image, CV_16U, 257);
  if (depth == CV_32F || depth == CV_64F) image.convertTo(image, depth, 1.0 / 255);
  return image;
}

std::map<std::string, nlohmann::json> by_item(const std::vector<nlohmann::json>& records) {
  std::map<std::string, nlohmann::json> out;
  for (const nlohmann::json& r : records) out[r["item"]] = r;
  return out;
}

TEST(EdgesContours, PipelineWritesContourImagesAndCounts) {
  Scratch dir;
  fs::create_directories(dir / "in");
  cv::imwrite((dir / "in/plate.png").string(), plate());
  Result r = vpipe({"run", pipeline_path("edges_contours.yaml"), "-i", (dir / "in").string(), "-o",
                    (dir / "out").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto records = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(records.size(), 1U);
  const nlohmann::json& out = records[0]["outputs"];
  const double edges = out["edges"]["edge_pixels"], contour = out["contour"]["contour_pixels"];
  // The outline is ~2 x (100 + 80) pixels, the hole's edge ~4 x 30 more: the contour keeps only the first.
  EXPECT_GT(edges, 400);
  EXPECT_NEAR(contour, 2 * (100 + 80), 40);
  const cv::Mat drawing = cv::imread((dir / "out/contours/plate_contour.png").string(), cv::IMREAD_COLOR);
  ASSERT_EQ(drawing.size(), cv::Size(160, 120));
  cv::Mat lit;
  cv::cvtColor(drawing, lit, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::countNonZero(lit(cv::Rect(55, 35, 50, 50))), 0) << "nothing drawn around the hole";
  EXPECT_EQ(cv::countNonZero(lit), static_cast<int>(contour));
  EXPECT_TRUE(fs::exists(dir / "out/overlays/plate_overlay.png"));
}

TEST(EdgesContours, EveryInputLayoutGivesAResultOrAClearError) {
  Scratch dir;
  fs::create_directories(dir / "in");
  cv::imwrite((dir / "in/colour.png").string(), plate());
  cv::imwrite((dir / "in/grey.png").string(), plate(CV_8U, 1));
  cv::imwrite((dir / "in/deep.png").string(), plate(CV_16U, 1));
  cv::imwrite((dir / "in/alpha.png").string(), plate(CV_8U, 4));
  cv::imwrite((dir / "in/float.tiff").string(), plate(CV_32F, 1));
  cv::imwrite((dir / "in/double.tiff").string(), plate(CV_64F, 1));
  cv::imwrite((dir / "in/black.png").string(), cv::Mat::zeros(50, 50, CV_8UC3));
  std::ofstream(dir / "in/empty.png").close();
  Result r = vpipe({"run", pipeline_path("edges_contours.yaml"), "-i", (dir / "in").string(), "-o",
                    (dir / "out").string(), "--set", "source.mode=unchanged", "--quiet"});
  EXPECT_EQ(r.exit_code, 1) << "two items fail, the others go on: " << r.err;
  auto records = by_item(read_jsonl(dir / "out/results.jsonl"));
  ASSERT_EQ(records.size(), 8U);
  const double reference = records["colour"]["outputs"]["contour"]["contour_pixels"];
  EXPECT_GT(reference, 300);
  for (const char* same : {"grey", "deep", "alpha", "float"}) {
    ASSERT_EQ(records[same]["status"], "ok") << same;
    EXPECT_EQ(records[same]["outputs"]["contour"]["contour_pixels"], reference)
        << same << " gives the colour image's contour";
  }
  const cv::Mat colour_overlay = cv::imread((dir / "out/overlays/colour_overlay.png").string());
  for (const char* same : {"grey", "deep", "alpha"}) {
    const cv::Mat overlay = cv::imread((dir / "out/overlays" / (std::string(same) + "_overlay.png")).string());
    ASSERT_EQ(overlay.size(), colour_overlay.size()) << same;
    EXPECT_LE(cv::norm(overlay, colour_overlay, cv::NORM_INF), 1)
        << same << ": the same picture, the source untouched by the edge stage";
  }
  EXPECT_EQ(records["black"]["status"], "ok");
  EXPECT_EQ(records["black"]["outputs"]["edges"]["edge_pixels"], 0);
  EXPECT_THAT(records["black"]["warnings"].dump(), HasSubstr("no edges found"));
  EXPECT_TRUE(fs::exists(dir / "out/contours/black_contour.png")) << "an empty contour is still a (black) picture";
  EXPECT_EQ(records["double"]["status"], "error");
  EXPECT_EQ(records["double"]["error"]["stage"], "edges (edges.Canny)");
  EXPECT_THAT(records["double"]["error"]["message"].get<std::string>(), HasSubstr("depth 64F (8U, 16U or 32F)"));
  EXPECT_EQ(records["empty"]["status"], "error");
  EXPECT_THAT(records["empty"]["error"]["message"].get<std::string>(), HasSubstr("empty.png"));
  EXPECT_FALSE(fs::exists(dir / "out/contours/empty_contour.png"));
}

TEST(EdgesContours, NormalisePipelineTurnsScalesAndReports) {
  Scratch dir;
  fs::create_directories(dir / "in");
  // A bar at 30 degrees with a knob at one end.
  cv::Mat image(300, 400, CV_8UC3, cv::Scalar(10, 10, 10));
  cv::ellipse(image, {200, 150}, {120, 25}, 30, 0, 360, cv::Scalar(230, 230, 230), cv::FILLED);
  cv::circle(image, {200 + 104, 150 + 60}, 35, cv::Scalar(230, 230, 230), cv::FILLED);
  cv::imwrite((dir / "in/bar.png").string(), image);
  const fs::path yaml = dir / "normalise.yaml";
  std::ofstream(yaml) << R"(vpipe: 1
source: {type: io.ImageFolder, params: {dir: "${input}"}}
stages:
  - {id: edges, type: edges.Canny, in: {image: source.image}}
  - {id: contour, type: contour.RayCast, in: {edges: edges.edges}}
  - {id: axis, type: shape.Orientation, in: {contour: contour.contour}}
  - {id: normal, type: shape.Normalize, in: {contour: contour.contour}, params: {size: 150, margin: 5}}
  - {id: drawing, type: contour.Draw, in: {contour: normal.contour}}
sinks:
  - {type: io.JsonLines, in: {axis: axis.axis, transform: normal.transform, contour: normal.contour}, params: {path: "${output}/results.jsonl"}}
  - {type: io.ImageWriter, in: {image: drawing.image}, params: {dir: "${output}"}}
)";
  Result r = vpipe({"run", yaml.string(), "-i", (dir / "in").string(), "-o", (dir / "out").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto records = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(records.size(), 1U);
  const nlohmann::json& out = records[0]["outputs"];
  const double angle = out["axis"]["angle_deg"];
  EXPECT_NEAR(std::fmod(angle, 180.0), 30.0, 3.0) << "the bar's axis";
  EXPECT_NEAR(out["transform"]["rotation_deg"].get<double>(), std::fmod(360.0 - angle, 360.0), 1e-6)
      << "turned onto +x";
  EXPECT_EQ(out["contour"]["width"], 150) << "the longer side fills the size";
  // The centre of the bar maps to where the transform says: scale * R * (p - centre) + origin.
  const nlohmann::json& t = out["transform"];
  EXPECT_NEAR(t["centre_x"].get<double>(), out["axis"]["centre_x"].get<double>(), 1e-9);
  EXPECT_GT(t["origin_x"].get<double>(), 5.0);
  EXPECT_LT(t["origin_x"].get<double>(), 145.0) << "the centre lands inside the normalised frame";
  EXPECT_LT(out["contour"]["height"].get<int>(), 100) << "a bar lying along x";
  const cv::Mat drawing = cv::imread((dir / "out/bar.png").string(), cv::IMREAD_GRAYSCALE);
  ASSERT_EQ(drawing.cols, 150);
  EXPECT_EQ(cv::countNonZero(drawing.colRange(0, 5)), 0) << "the margin";
  EXPECT_GT(cv::countNonZero(drawing.colRange(5, 6)), 0) << "the shape touches the margin";
}

// An arrow: a bar with a wide head, pointing along `degrees`, as a closed polygon.
std::vector<cv::Point> arrow(cv::Point2d centre, double length, double degrees) {
  const double a = degrees * CV_PI / 180, half = length / 2;
  const cv::Point2d d(std::cos(a), std::sin(a)), n(-d.y, d.x);
  const double w = length / 16, head = length / 5, wing = length / 6;
  std::vector<cv::Point> out;
  for (cv::Point2d p : {centre - half * d + w * n, centre + (half - head) * d + w * n,
                        centre + (half - head) * d + wing * n, centre + half * d, centre + (half - head) * d - wing * n,
                        centre + (half - head) * d - w * n, centre - half * d - w * n}) {
    out.emplace_back(cvRound(p.x), cvRound(p.y));
  }
  return out;
}

TEST(EdgesContours, NormaliseToTemplateTurnsEachPhotoOntoTheDrawing) {
  Scratch dir;
  fs::create_directories(dir / "in");
  cv::Mat drawing(300, 300, CV_8UC3, cv::Scalar(255, 255, 255));  // the manual's line art, pointing along +x
  cv::polylines(drawing, arrow({150, 150}, 220, 0), true, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::imwrite((dir / "template.png").string(), drawing);
  const std::vector<double> turns{30, 135, 200, 290};
  for (double degrees : turns) {
    cv::Mat photo(360, 480, CV_8UC3, cv::Scalar(40, 50, 60));
    cv::fillPoly(photo, std::vector<std::vector<cv::Point>>{arrow({240, 180}, 260, degrees)}, cv::Scalar(200, 190, 170),
                 cv::LINE_AA);
    cv::imwrite((dir / "in" / ("arrow_" + std::to_string(static_cast<int>(degrees)) + ".png")).string(), photo);
  }
  Result r = vpipe({"run", pipeline_path("normalise_to_template.yaml"), "-i", (dir / "in").string(), "-o",
                    (dir / "out").string(), "--set", "template=" + (dir / "template.png").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto records = by_item(read_jsonl(dir / "out/results.jsonl"));
  ASSERT_EQ(records.size(), turns.size());
  for (double degrees : turns) {
    const std::string item = "arrow_" + std::to_string(static_cast<int>(degrees));
    const nlohmann::json& t = records[item]["outputs"]["transform"];
    const double rotation = t["rotation_deg"], expected = std::fmod(360.0 - degrees, 360.0);
    const double error = std::min(std::abs(rotation - expected), 360.0 - std::abs(rotation - expected));
    EXPECT_LT(error, 3.0) << item << ": turned by " << rotation << ", back onto the drawing is " << expected;
    const double chosen = t["half_turn"] == 1 ? t["cost_theta_pi"].get<double>() : t["cost_theta"].get<double>();
    const double other = t["half_turn"] == 1 ? t["cost_theta"].get<double>() : t["cost_theta_pi"].get<double>();
    EXPECT_LT(chosen, 2.0) << item << ": the turned contour lies on the drawing's";
    EXPECT_GT(other, 1.5 * chosen) << item << ": the other half-turn is clearly worse (measured: 2-2.7 times the cost)";
    EXPECT_EQ(records[item]["outputs"]["contour"]["width"], 150);
    EXPECT_TRUE(fs::exists(dir / "out/normalised" / (item + "_normalised.png")));
  }
}

TEST(EdgesContours, StageParametersAreCheckedBeforeAnythingRuns) {
  Scratch dir;
  write_images(dir / "in", 1);
  Result r = vpipe({"run", pipeline_path("edges_contours.yaml"), "-i", (dir / "in").string(), "-o",
                    (dir / "out").string(), "--set", "contour.rays=0", "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("rays"));
  r = vpipe({"run", pipeline_path("edges_contours.yaml"), "-i", (dir / "in").string(), "-o", (dir / "out").string(),
             "--set", "edges.median=4", "--quiet"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("stage 'edges (edges.Canny)': parameter 'median': must be odd or 0, got 4"));
  EXPECT_FALSE(fs::exists(dir / "out/results.jsonl"));
}

// The map over an item's views: multiview_contours on 2 items of 4 views gives, view by view, what
// edges_contours gives on each photo alone, in view order, with --jobs 1 and 2; its taps, timings
// and overlays are per view.
TEST(MultiView, AMapGivesEachViewWhatASeparateRunGivesIt) {
  Scratch dir;
  Result made = run_script(quote(VP_TEST_MAKE_SHAPES) + " " + quote((dir / "in").string()) + " --count 2 --views 4");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  ASSERT_EQ(vpipe({"run", pipeline_path("edges_contours.yaml"), "-i", (dir / "in").string(), "-o",
                   (dir / "alone").string(), "--quiet"})
                .exit_code,
            0);
  std::map<std::string, nlohmann::json> alone = by_item(read_jsonl(dir / "alone/results.jsonl"));
  ASSERT_EQ(alone.size(), 8u);
  for (const char* jobs : {"1", "2"}) {
    const fs::path out = dir / (std::string("mapped") + jobs);
    Result r = vpipe({"run", pipeline_path("multiview_contours.yaml"), "-i", (dir / "in").string(), "-o", out.string(),
                      "--jobs", jobs, "--tap", "contour.contour", "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::vector<nlohmann::json> records = read_jsonl(out / "results.jsonl");
    ASSERT_EQ(records.size(), 2u);
    for (const nlohmann::json& record : records) {
      const std::string item = record["item"];
      ASSERT_EQ(record["outputs"]["edges"].size(), 4u) << item;
      for (int v = 0; v < 4; ++v) {
        const std::string view = item + "_cam" + std::to_string(v);
        const nlohmann::json& edges = record["outputs"]["edges"][static_cast<std::size_t>(v)];
        const nlohmann::json& contour = record["outputs"]["contour"][static_cast<std::size_t>(v)];
        EXPECT_EQ(edges["view"], view) << "jobs " << jobs << ": views in order";
        EXPECT_EQ(edges["value"], alone.at(view)["outputs"]["edges"]) << view;
        EXPECT_EQ(contour["value"], alone.at(view)["outputs"]["contour"]) << view;
        EXPECT_TRUE(record["timings_ms"].contains("edges/" + view)) << record["timings_ms"];
        EXPECT_TRUE(fs::exists(out / "taps/contour.contour" / item / (view + ".png"))) << view;
        EXPECT_TRUE(fs::exists(out / "overlays" / item / (view + ".png"))) << view;
      }
    }
  }
}

TEST(MultiView, GraphDrawsTheMapAsACluster) {
  Result r = vpipe({"graph", pipeline_path("multiview_contours.yaml")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("subgraph \"cluster_each_view\""));
  EXPECT_THAT(r.out, HasSubstr("each_view: once per view of source.views"));
  EXPECT_THAT(r.out, HasSubstr("\"edges\" -> \"sink1\" [label=\"stats → edges\\nvp.Views<vp.Measurements>\"]"));
}

// A stage's own rules (odd sizes, ordered pairs) are part of its contract: `validate` reports them,
// all at once, at the value in the file, as it reports a range.
TEST(EdgesContours, ValidateRunsTheStagesRules) {
  Scratch dir;
  std::string text = slurp(pipeline_path("edges_contours.yaml"));
  const std::string from = "params: {sigma: 1.4, median: 3, low: 40, high: 120}";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "params: {sigma: 1.4, ksize: 4, median: 4, low: 200, high: 120}");
  std::ofstream(dir / "bad.yaml") << text;
  Result r = vpipe({"validate", (dir / "bad.yaml").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, MatchesRegex("(.|\n)*bad.yaml:[0-9]+:[0-9]+: error: stage 'edges \\(edges.Canny\\)': parameter "
                                  "'ksize': must be odd or 0, got 4(.|\n)*"));
  EXPECT_THAT(r.err, HasSubstr("parameter 'median': must be odd or 0, got 4"));
  EXPECT_THAT(r.err, HasSubstr("parameter 'low': 200 is above 'high' (120)"));
  EXPECT_THAT(r.err, HasSubstr("3 error(s)"));
  Result set = vpipe({"validate", pipeline_path("edges_contours.yaml"), "--set", "edges.low=200"});
  EXPECT_EQ(set.exit_code, 2);
  EXPECT_THAT(set.err, HasSubstr("<command line>: error: stage 'edges (edges.Canny)': parameter 'low': 200 is above"));
}

// image.CutOut: one colour's region of a page, cropped, the rest the background; a colour that is
// not hex is a validation error, and a region the mask lacks fails the item with the colour.
TEST(CutOut, ARegionOfAColourMaskIsCutOutOfThePage) {
  Scratch dir;
  fs::create_directories(dir / "in");
  cv::Mat page(100, 150, CV_8UC1, cv::Scalar(200));
  cv::line(page, {0, 50}, {149, 50}, cv::Scalar(0), 3);  // a line across both regions
  cv::imwrite((dir / "in/page.png").string(), page);
  cv::Mat mask(100, 150, CV_8UC3, cv::Scalar(0, 0, 0));
  mask(cv::Rect(10, 20, 40, 60)).setTo(cv::Scalar(74, 255, 0));   // 00FF4A as BGR
  mask(cv::Rect(80, 10, 50, 80)).setTo(cv::Scalar(0, 223, 255));  // FFDF00
  cv::imwrite((dir / "mask.png").string(), mask);
  auto pipeline = [&](const std::string& colour) {
    std::ofstream(dir / "cut.yaml") << R"(vpipe: 1
name: cut
source: {type: io.ImageFolder, params: {dir: "${input}", mode: grayscale}}
stages:
  - {id: regions, type: io.ImageFile, params: {path: ")" +
                                           (dir / "mask.png").string() + R"(", mode: color}}
  - {id: drawing, type: image.CutOut, in: {image: source.image, mask: regions.image}, params: {colour: ")" +
                                           colour + R"(", margin: 2, background: 255}}
sinks:
  - {type: io.JsonLines, in: {region: drawing.region}, params: {path: "${output}/results.jsonl"}}
  - {type: io.ImageWriter, in: {image: drawing.image}, params: {dir: "${output}/cut"}}
)";
    fs::remove_all(dir / "out");
    return vpipe(
        {"run", (dir / "cut.yaml").string(), "-i", (dir / "in").string(), "-o", (dir / "out").string(), "--quiet"});
  };
  Result r = pipeline("#00FF4A");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json region = read_jsonl(dir / "out/results.jsonl").at(0)["outputs"]["region"];
  EXPECT_EQ(region["x"], 8);
  EXPECT_EQ(region["y"], 18);
  EXPECT_EQ(region["width"], 44);
  EXPECT_EQ(region["height"], 64);
  EXPECT_EQ(region["pixels"], 40 * 60);
  const cv::Mat cut = cv::imread((dir / "out/cut/page.png").string(), cv::IMREAD_GRAYSCALE);
  ASSERT_EQ(cut.size(), cv::Size(44, 64));
  EXPECT_EQ(cut.at<uchar>(1, 1), 255) << "the margin is background";
  EXPECT_EQ(cut.at<uchar>(50 - 18, 20), 0) << "the line inside the region is kept";
  EXPECT_EQ(cut.at<uchar>(10, 20), 200) << "the page inside the region is kept";

  Result bad = pipeline("green");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("parameter 'colour': must be six hex digits"));
  Result missing = pipeline("123456");
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_THAT(slurp(dir / "out/results.jsonl"), HasSubstr("the mask has no pixel of the region 123456"));
}

}  // namespace
}  // namespace vp::test
