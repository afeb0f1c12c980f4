// The fdcm stages through the vpipe CLI: the demo pipeline on a generated query (a drawn
// template found where it was drawn, the overlay written), and bad templates or parameters as
// clear errors naming the file with a non-zero exit.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <regex>

#include "support/cli.hpp"

namespace vp::test {
namespace {

using ::testing::HasSubstr;

// A segment-file template (a house: square body, triangle roof) and a query edge map with the
// house drawn at (60, 40) and scale 1, and clutter elsewhere.
void write_house(const fs::path& dir) {
  std::ofstream(dir / "house.txt")
      << "41 61\n7\n0 20 40 20\n40 20 40 60\n40 60 0 60\n0 60 0 20\n0 20 20 0\n20 0 40 20\n15 60 15 40\n";
  cv::Mat query = cv::Mat::zeros(200, 260, CV_8UC1);
  const cv::Point o(60, 40);
  auto line = [&](int x1, int y1, int x2, int y2) {
    cv::line(query, o + cv::Point(x1, y1), o + cv::Point(x2, y2), 255);
  };
  line(0, 20, 40, 20), line(40, 20, 40, 60), line(40, 60, 0, 60), line(0, 60, 0, 20), line(0, 20, 20, 0),
      line(20, 0, 40, 20), line(15, 60, 15, 40);
  cv::circle(query, {190, 120}, 30, 255);
  cv::line(query, {150, 180}, {250, 170}, 255);
  fs::create_directories(dir / "in");
  cv::imwrite((dir / "in/query.pgm").string(), query);
}

std::vector<std::string> demo(const Scratch& dir, const std::string& template_file,
                              std::vector<std::string> extra = {}) {
  std::vector<std::string> args{"run",    pipeline_path("fdcm_demo.yaml"), "--input",  (dir / "in").string(),
                                "--set",  "template=" + template_file,     "--output", (dir / "out").string(),
                                "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// The peak memory a run reports on its summary line, in MB.
double peak_megabytes(const std::string& err) {
  std::smatch m;
  const std::regex peak("peak memory ([0-9]+) MB");
  if (!std::regex_search(err, m, peak)) throw std::runtime_error("no peak memory in: " + err);
  return std::stod(m[1]);
}

// A folder of `count` items that are one query edge map (links to one file, made at once).
fs::path linked_queries(const Scratch& dir, int count) {
  const fs::path in = dir / ("in" + std::to_string(count));
  fs::create_directories(in);
  if (!fs::exists(dir / "query.pgm")) {
    cv::Mat query = cv::Mat::zeros(300, 400, CV_8UC1);
    for (int i = 0; i < 12; ++i) cv::line(query, {20 + 30 * i, 20}, {380 - 25 * i, 280}, 255);
    cv::imwrite((dir / "query.pgm").string(), query);
  }
  for (int i = 0; i < count; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "q%04d.pgm", i);
    fs::create_symlink(dir / "query.pgm", in / name);
  }
  return in;
}

// Stages reuse their fields and the allocator its memory from item to item, yet a run holds no
// more at its peak than one that allocates every item afresh (VP_POOLS=off), and no more after
// 1,000 items than after 100. The matcher, at one scale, is what builds each field.
TEST(FdcmCli, PoolsKeepPeakMemoryFlat) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer holds freed memory in quarantine: peak memory grows with every allocation";
#endif
  Scratch dir;
  write_house(dir.path());
  std::ofstream(dir / "field.yaml") << R"(vpipe: 1
name: fields
source: {type: io.ImageFolder, params: {dir: "${input}", pattern: "*.pgm", mode: grayscale}}
stages:
  - {id: templates, type: fdcm.Templates, params: {path: ")" +
                                           (dir / "house.txt").string() + R"("}}
  - {id: edges, type: edges.FromLineArt, in: {image: source.image}, params: {polarity: bright_lines, threshold: 0, thin: false}}
  - {id: field, type: fdcm.Field, in: {edges: edges.edges}}
  - id: match
    type: fdcm.Match
    in: {field: field.field, templates: templates.templates}
    params: {template_scale: 1, scale_from: 0, scale_to: 0, aspect_from: 0, aspect_to: 0}
sinks:
  - {type: io.JsonLines, in: {field: field.stats, match: match.stats}, params: {path: "${output}/results.jsonl"}}
)";
  struct Run {
    double peak_mb, seconds;
  };
  auto run = [&](int items, const std::string& pools) {
    const fs::path in = fs::exists(dir / ("in" + std::to_string(items))) ? dir / ("in" + std::to_string(items))
                                                                         : linked_queries(dir, items);
    const auto start = std::chrono::steady_clock::now();
    Result r =
        vpipe({"run", (dir / "field.yaml").string(), "-i", in.string(), "-o", (dir / "out").string(), "--jobs", "2"},
              "VP_POOLS=" + pools);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_THAT(r.err, HasSubstr(std::to_string(items) + " items: " + std::to_string(items) + " ok"));
    return Run{peak_megabytes(r.err), seconds};
  };
  const Run on = run(1000, "on"), off = run(1000, "off"), on_100 = run(100, "on");
  // The figures docs/PERFORMANCE.md quotes.
  std::printf("1,000 items, --jobs 2: pools on %.0f MB in %.2f s, off %.0f MB in %.2f s; 100 items, on: %.0f MB\n",
              on.peak_mb, on.seconds, off.peak_mb, off.seconds, on_100.peak_mb);
  // Peak RSS moves by a MB or two with the threads' timing (CI saw 95 against 93 MB). One more kept
  // field (60 channels of 400 x 300 cells) is larger than the margin; one kept per item, far larger.
  const double margin_mb = 3;
  EXPECT_LE(on.peak_mb, off.peak_mb + margin_mb) << "pools on " << on.peak_mb << " MB, off " << off.peak_mb << " MB";
  EXPECT_LE(on.peak_mb, on_100.peak_mb + margin_mb)
      << "1,000 items " << on.peak_mb << " MB, 100 items " << on_100.peak_mb << " MB";
}

TEST(FdcmCli, DemoPipelineFindsTheDrawnTemplate) {
  Scratch dir;
  write_house(dir.path());
  // At template_scale 1 and query scale 1 the house is drawn at its own size.
  Result r = vpipe(
      demo(dir, (dir / "house.txt").string(), {"--set", "match.template_scale=1", "--set", "match.scale_from=0"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto records = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(records.size(), 1U);
  const nlohmann::json& found = records[0]["outputs"]["match"]["detections"];
  ASSERT_GE(found.size(), 1U);
  EXPECT_NEAR(found[0]["x"].get<int>(), 60, 2);
  EXPECT_NEAR(found[0]["y"].get<int>(), 40, 2);
  EXPECT_NEAR(found[0]["w"].get<int>(), 41, 2);
  EXPECT_NEAR(found[0]["h"].get<int>(), 61, 2);
  EXPECT_LT(found[0]["cost"].get<double>(), 0.03);
  EXPECT_EQ(found[0]["template"], "house");
  for (const char* key : {"scale", "aspect", "angle", "template_index"}) EXPECT_TRUE(found[0].contains(key)) << key;
  for (std::size_t i = 1; i < found.size(); ++i)
    EXPECT_LE(found[i - 1]["cost"].get<double>(), found[i]["cost"].get<double>()) << "sorted by cost";
  const cv::Mat overlay = cv::imread((dir / "out/overlays/query_fdcm.png").string(), cv::IMREAD_COLOR);
  ASSERT_EQ(overlay.size(), cv::Size(260, 200));
  cv::Mat green;
  cv::inRange(overlay, cv::Scalar(0, 150, 0), cv::Scalar(120, 255, 120), green);
  EXPECT_GT(cv::countNonZero(green(cv::Rect(55, 35, 52, 72))), 150)
      << "the matched template drawn in green on the house";
}

// fdcm.Field straight from a contour (its pixels and tangent orientations), with no drawing,
// thresholding and thinning of it in between: the house's outer contour finds its outline.
TEST(FdcmCli, AFieldOfAContourFindsTheTemplate) {
  Scratch dir;
  write_house(dir.path());
  std::ofstream(dir / "outline.txt") << "41 61\n5\n0 20 20 0\n20 0 40 20\n40 20 40 60\n40 60 0 60\n0 60 0 20\n";
  std::ofstream(dir / "contour.yaml") << R"(vpipe: 1
name: contour_field
source: {type: io.ImageFolder, params: {dir: "${input}", pattern: "*.pgm", mode: grayscale}}
stages:
  - {id: templates, type: fdcm.Templates, params: {path: ")" +
                                             (dir / "outline.txt").string() + R"("}}
  - {id: edges, type: edges.FromLineArt, in: {image: source.image}, params: {polarity: bright_lines, threshold: 0}}
  - {id: contour, type: contour.RayCast, in: {edges: edges.edges}}
  - {id: field, type: fdcm.Field, in: {contour: contour.contour}}
  - id: match
    type: fdcm.Match
    in: {field: field.field, templates: templates.templates}
    params: {template_scale: 1, scale_from: 0, scale_to: 0, aspect_from: 0, aspect_to: 0, threshold: 0.2}
sinks:
  - {type: io.JsonLines, in: {field: field.stats, match: match.detections}, params: {path: "${output}/results.jsonl"}}
)";
  // Only the house: its outer contour is what the ray casting keeps.
  cv::Mat query = cv::imread((dir / "in/query.pgm").string(), cv::IMREAD_GRAYSCALE);
  query(cv::Rect(120, 0, 140, 200)).setTo(0);
  query(cv::Rect(0, 150, 120, 50)).setTo(0);
  cv::imwrite((dir / "in/query.pgm").string(), query);
  Result r = vpipe(
      {"run", (dir / "contour.yaml").string(), "-i", (dir / "in").string(), "-o", (dir / "out").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto records = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(records.size(), 1U);
  EXPECT_GT(records[0]["outputs"]["field"]["edge_pixels"].get<double>(), 150);
  const nlohmann::json& found = records[0]["outputs"]["match"]["detections"];
  ASSERT_GE(found.size(), 1U) << records[0].dump();
  EXPECT_NEAR(found[0]["x"].get<int>(), 60, 2);
  EXPECT_NEAR(found[0]["y"].get<int>(), 40, 2);
  EXPECT_LT(found[0]["cost"].get<double>(), 0.06);  // 0.035 measured: the contour is the line's outer pixels
}

// A folder of drawings becomes a folder of segment-file templates, which fdcm.Templates loads.
TEST(FdcmCli, DrawingsAreWrittenAsSegmentFileTemplates) {
  Scratch dir;
  fs::create_directories(dir / "drawings");
  for (int i = 0; i < 3; ++i) {
    cv::Mat drawing(120, 100, CV_8UC1, cv::Scalar(255));
    cv::rectangle(drawing, cv::Rect(10 + 5 * i, 10, 60, 90 - 10 * i), cv::Scalar(0), 2);
    cv::imwrite((dir / ("drawings/part" + std::to_string(i) + ".png")).string(), drawing);
  }
  std::ofstream(dir / "convert.yaml") << R"(vpipe: 1
name: drawings_to_templates
source: {type: io.ImageFolder, params: {dir: "${input}", mode: grayscale}}
stages:
  - {id: edges, type: edges.FromLineArt, in: {image: source.image}}
  - {id: lines, type: lines.Fit, in: {edges: edges.edges}}
sinks:
  - {type: fdcm.SegmentFileWriter, in: {lines: lines.lines}, params: {dir: "${output}/templates"}}
)";
  Result r = vpipe({"run", (dir / "convert.yaml").string(), "-i", (dir / "drawings").string(), "-o",
                    (dir / "out").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(fs::exists(dir / ("out/templates/part" + std::to_string(i) + ".txt")));
  const std::string first = slurp(dir / "out/templates/part0.txt");
  EXPECT_EQ(first.rfind("100 120\n", 0), 0u) << "width and height first: " << first;
  // Back in as a template set: the demo pipeline loads the folder and matches every template.
  Result back = vpipe({"run", pipeline_path("fdcm_demo.yaml"), "-i", (dir / "drawings").string(), "-o",
                       (dir / "matched").string(), "--set", "template=" + (dir / "out/templates").string(), "--quiet"});
  ASSERT_EQ(back.exit_code, 0) << back.err;
  const auto records = read_jsonl(dir / "matched/results.jsonl");
  ASSERT_EQ(records.size(), 3U);
  EXPECT_EQ(records[0]["outputs"]["match"]["per_template"].size(), 3U) << "the three written templates";
}

// A template made by a once-per-run chain of stages (a drawing read, its lines fitted) instead
// of read from a file: it runs once per run and finds the house in the query.
TEST(FdcmCli, ATemplateFromAChainOfStagesRunsOncePerRunAndMatches) {
  Scratch dir;
  write_house(dir.path());
  cv::Mat drawing(70, 50, CV_8UC1, cv::Scalar(255));  // the house as a manual draws it: dark on white
  const cv::Point o(4, 4);
  for (const auto& [a, b] : std::vector<std::pair<cv::Point, cv::Point>>{{{0, 20}, {40, 20}},
                                                                         {{40, 20}, {40, 60}},
                                                                         {{40, 60}, {0, 60}},
                                                                         {{0, 60}, {0, 20}},
                                                                         {{0, 20}, {20, 0}},
                                                                         {{20, 0}, {40, 20}},
                                                                         {{15, 60}, {15, 40}}})
    cv::line(drawing, o + a, o + b, cv::Scalar(0));
  cv::imwrite((dir / "drawing.png").string(), drawing);
  std::ofstream(dir / "chain.yaml") << R"(vpipe: 1
name: template_chain
source: {type: io.ImageFolder, params: {dir: "${input}", pattern: "*.pgm", mode: grayscale}}
stages:
  - {id: drawing, type: io.ImageFile, params: {path: ")" +
                                           (dir / "drawing.png").string() + R"(", mode: grayscale}}
  - {id: drawing_edges, type: edges.FromLineArt, in: {image: drawing.image}}
  - {id: drawing_lines, type: lines.Fit, in: {edges: drawing_edges.edges}}
  - {id: templates, type: fdcm.TemplatesFromLines, in: {lines: drawing_lines.lines}, params: {name: house, part: "7"}}
  - {id: edges, type: edges.FromLineArt, in: {image: source.image}, params: {polarity: bright_lines, threshold: 0, thin: false}}
  - {id: lines, type: lines.Fit, in: {edges: edges.edges}}
  - {id: field, type: fdcm.Field, in: {lines: lines.lines}}
  - id: match
    type: fdcm.Match
    in: {field: field.field, templates: templates.templates}
    params: {template_scale: 1, scale_from: 0, scale_to: 0}
sinks:
  - {type: io.JsonLines, in: {match: match.detections}, params: {path: "${output}/results.jsonl"}}
)";
  Result r = vpipe({"run", (dir / "chain.yaml").string(), "-i", (dir / "in").string(), "-o", (dir / "out").string(),
                    "--trace", (dir / "trace.json").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json trace = nlohmann::json::parse(slurp(dir / "trace.json"));
  int runs = 0;
  for (const nlohmann::json& e : trace["traceEvents"]) runs += e["name"] == "templates" && e["args"]["item"] == "(run)";
  EXPECT_EQ(runs, 1) << "the template chain runs once per run";
  const auto records = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(records.size(), 1U);
  const nlohmann::json& found = records[0]["outputs"]["match"]["detections"];
  ASSERT_GE(found.size(), 1U) << records[0].dump();
  EXPECT_EQ(found[0]["template"], "house");
  EXPECT_NEAR(found[0]["x"].get<int>(), 60, 2) << "the box is the drawn lines' extent, where the query has them";
  EXPECT_NEAR(found[0]["y"].get<int>(), 40, 2);
}

TEST(FdcmCli, BadTemplatesAreErrorsNamingTheFile) {
  Scratch dir;
  write_house(dir.path());
  std::ofstream(dir / "broken.txt") << "41 61\n2\n0 20 40 20\n";
  Result r = vpipe(demo(dir, (dir / "broken.txt").string()));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("broken.txt"));
  EXPECT_THAT(r.err, HasSubstr("declares 2 segments but has 1"));
  EXPECT_FALSE(fs::exists(dir / "out/results.jsonl")) << "no complete-looking results after a failed run";

  r = vpipe(demo(dir, (dir / "missing.txt").string()));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("parameter 'path': '" + (dir / "missing.txt").string() + "' does not exist"));

  std::ofstream(dir / "empty.txt") << "41 61\n0\n";
  r = vpipe(demo(dir, (dir / "empty.txt").string()));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("empty.txt: has no line segments"));
}

TEST(FdcmCli, TemplateLargerThanTheQueryIsSaidAndFindsNothing) {
  Scratch dir;
  write_house(dir.path());
  std::ofstream(dir / "huge.txt") << "900 900\n1\n0 0 899 899\n";
  Result r =
      vpipe(demo(dir, (dir / "huge.txt").string(), {"--set", "match.template_scale=1", "--set", "match.scale_from=0"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("huge.txt is larger than the query"));
  const auto records = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(records.size(), 1U);
  EXPECT_TRUE(records[0]["outputs"]["match"]["detections"].empty());
}

TEST(FdcmCli, QueryWithoutEdgesWarnsAndFindsNothingUnderTheThreshold) {
  Scratch dir;
  write_house(dir.path());
  cv::imwrite((dir / "in/query.pgm").string(), cv::Mat::zeros(120, 120, CV_8UC1));
  Result r = vpipe(demo(dir, (dir / "house.txt").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("no edge pixels"));
  EXPECT_TRUE(read_jsonl(dir / "out/results.jsonl")[0]["outputs"]["match"]["detections"].empty());
}

// Every placement kept (issue 16's 132 s on one edge map): the run ends, and says the result is
// too large to be meant.
TEST(FdcmCli, AThresholdThatKeepsEveryPlacementIsSaid) {
  Scratch dir;
  write_house(dir.path());
  Result r = vpipe(demo(dir, (dir / "house.txt").string(),
                        {"--set", "match.threshold=100", "--set", "match.nms_iou=1", "--set", "match.top_k=20000",
                         "--set", "match.per_template_k=20000"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("placements under the threshold: a result this large says the threshold lets nearly "
                               "every placement through"));
  const auto records = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(records.size(), 1U);
  EXPECT_GE(records[0]["outputs"]["match"]["detections"].size(), 10000U);
}

TEST(FdcmCli, BadParametersAreRejectedBeforeTheRun) {
  Scratch dir;
  write_house(dir.path());
  for (const std::string bad : {"match.threshold=-1", "match.threshold=nan", "field.truncation=0", "field.channels=0",
                                "match.step=0", "field.direction_cost=-0.5", "match.template_scale=nan"}) {
    Result r = vpipe(demo(dir, (dir / "house.txt").string(), {"--set", bad}));
    EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(bad.substr(bad.find('.') + 1, bad.find('=') - bad.find('.') - 1))) << bad;
  }
}

// What validate cannot know without reading files (a template that is malformed, a folder with no
// images) is found when the run starts; both are reported, before any item runs.
TEST(FdcmCli, StartUpErrorsAreReportedTogether) {
  Scratch dir;
  write_house(dir.path());
  Result missing = vpipe({"run", pipeline_path("fdcm_photos.yaml"), "-i", (dir / "no_such_dir").string(), "-o",
                          (dir / "out").string(), "--set", "template=" + (dir / "no_such_template.txt").string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("parameter 'dir': '" + (dir / "no_such_dir").string() + "' does not exist"));
  EXPECT_THAT(missing.err,
              HasSubstr("parameter 'path': '" + (dir / "no_such_template.txt").string() + "' does not exist"));

  fs::create_directories(dir / "empty");
  std::ofstream(dir / "broken.txt") << "41 61\n2\n0 20 40 20\n";
  Result found = vpipe({"run", pipeline_path("fdcm_photos.yaml"), "-i", (dir / "empty").string(), "-o",
                        (dir / "out").string(), "--set", "template=" + (dir / "broken.txt").string()});
  EXPECT_EQ(found.exit_code, 2);
  EXPECT_THAT(found.err, HasSubstr("source 'source (io.ImageFolder)': no images matching"));
  EXPECT_THAT(found.err, HasSubstr("stage 'templates (fdcm.Templates)' failed: "));
  EXPECT_THAT(found.err, HasSubstr("broken.txt"));
  EXPECT_FALSE(fs::exists(dir / "out/results.jsonl"));
}

// Once-per-run stages are in the trace, as the run's own item "(run)"; vp.Detections can be tapped.
TEST(FdcmCli, TheTraceHoldsOncePerRunStagesAndDetectionsCanBeTapped) {
  Scratch dir;
  write_house(dir.path());
  Result r = vpipe(
      demo(dir, (dir / "house.txt").string(), {"--trace", (dir / "trace.json").string(), "--tap", "match.detections"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json trace = nlohmann::json::parse(slurp(dir / "trace.json"));
  bool templates = false;
  for (const nlohmann::json& e : trace["traceEvents"]) {
    templates |= e["name"] == "templates" && e["args"]["item"] == "(run)";
  }
  EXPECT_TRUE(templates) << trace.dump();
  EXPECT_TRUE(fs::exists(dir / "out/taps/match.detections/query.png"));
}

// fdcm.Match's rule (each series from its first to its last) is checked by validate, as ranges are.
TEST(FdcmCli, ValidateRefusesASeriesThatRunsBackwards) {
  Result r = vpipe({"validate", pipeline_path("fdcm_demo.yaml"), "--set", "match.scale_from=1", "--set",
                    "match.scale_to=0", "--set", "match.angle_from=10", "--set", "match.angle_to=-10"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("error: stage 'match (fdcm.Match)': parameter 'scale_from': is above 'scale_to'"));
  Result angles = vpipe(
      {"validate", pipeline_path("fdcm_demo.yaml"), "--set", "match.angle_from=10", "--set", "match.angle_to=-10"});
  EXPECT_EQ(angles.exit_code, 2);
  EXPECT_THAT(angles.err, HasSubstr("parameter 'angle_from': is above 'angle_to'"));
}

TEST(FdcmCli, QueryScalesBeyondMemoryAreAClearError) {
  Scratch dir;
  write_house(dir.path());
  Result r = vpipe(demo(dir, (dir / "house.txt").string(), {"--set", "match.scale_to=40"}));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("GB of fields"));
  EXPECT_THAT(r.err, HasSubstr("lower scale_to or scale_base"));
}

}  // namespace
}  // namespace vp::test
