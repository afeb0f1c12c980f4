// `vpipe run --tap STAGE.PORT`: a stage output drawn for every item, and the errors that stop a
// run with a wrong tap before anything is read.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/cli.hpp"

namespace vp::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// The files under `dir`, relative to it, sorted.
std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out.push_back(fs::relative(e.path(), dir).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

cv::Mat read_png(const fs::path& file) { return cv::imread(file.string(), cv::IMREAD_UNCHANGED); }

Result run_threshold_stats(const Scratch& dir, std::vector<std::string> extra) {
  std::vector<std::string> args{
      "run",    pipeline_path("threshold_stats.yaml"), "-i", (dir / "in").string(), "-o", (dir / "out").string(),
      "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return vpipe(args);
}

TEST(Tap, WritesOneImageOfTheStageOutputPerItem) {
  Scratch dir;
  write_images(dir / "in", 3);
  Result r = run_threshold_stats(dir, {"--tap", "mask.image", "--tap", "gray.image", "--tap", "source.image"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(files_in(dir / "out/taps"),
            (std::vector<std::string>{"gray.image/img00.png", "gray.image/img01.png", "gray.image/img02.png",
                                      "mask.image/img00.png", "mask.image/img01.png", "mask.image/img02.png",
                                      "source.image/img00.png", "source.image/img01.png", "source.image/img02.png"}));
  for (int i = 0; i < 3; ++i) {
    std::string name = "img0" + std::to_string(i) + ".png";
    cv::Mat mask = read_png(dir / "out/taps/mask.image" / name);
    ASSERT_EQ(mask.type(), CV_8UC1) << name;
    EXPECT_EQ(mask.size(), cv::Size(64, 48 + i)) << "the input's size";
    EXPECT_EQ(cv::countNonZero((mask != 0) & (mask != 255)), 0) << "a threshold's output is binary";
    EXPECT_GT(cv::countNonZero(mask), 0) << "the dark disc is in it";
    EXPECT_EQ(slurp(dir / "out/taps/mask.image" / name),
              slurp(dir / "out/masks" / ("img0" + std::to_string(i) + "_mask.png")))
        << "the same image the pipeline's own image sink writes";
    EXPECT_EQ(read_png(dir / "out/taps/gray.image" / name).type(), CV_8UC1);
    EXPECT_EQ(read_png(dir / "out/taps/source.image" / name).type(), CV_8UC3);
  }
  for (const nlohmann::json& rec : read_jsonl(dir / "out/results.jsonl")) {
    EXPECT_EQ(rec["status"], "ok");
    EXPECT_FALSE(rec.contains("warnings")) << rec;
  }
}

TEST(Tap, TwoJobsWriteTheSameFiles) {
  Scratch dir;
  write_images(dir / "in", 12);
  for (const char* jobs : {"1", "2"}) {
    Result r = run_threshold_stats(dir, {"--jobs", jobs, "--tap", "blur.image", "--tap", "mask.image", "--tap-dir",
                                         (dir / ("taps" + std::string(jobs))).string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  std::vector<std::string> one = files_in(dir / "taps1");
  ASSERT_EQ(one.size(), 24u);
  EXPECT_EQ(one, files_in(dir / "taps2"));
  for (const std::string& f : one) EXPECT_EQ(slurp(dir / "taps1" / f), slurp(dir / "taps2" / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "out/taps")) << "--tap-dir replaces <output>/taps";
}

TEST(Tap, ItemsThatFailedBeforeTheStageHaveNoTapFile) {
  Scratch dir;
  write_images(dir / "in", 2);
  write_truncated_png(dir / "in/img00_corrupt.png");
  Result r = run_threshold_stats(dir, {"--tap", "source.image", "--tap", "mask.image"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(files_in(dir / "out/taps"), (std::vector<std::string>{"mask.image/img00.png", "mask.image/img01.png",
                                                                  "source.image/img00.png", "source.image/img01.png"}));
}

TEST(Tap, KeysWithFoldersBecomeSubfolders) {
  Scratch dir;
  write_images(dir / "in/sub", 1);
  Result r = run_threshold_stats(dir, {"--set", "source.recursive=true", "--tap", "mask.image"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(files_in(dir / "out/taps"), std::vector<std::string>{"mask.image/sub/img00.png"});
}

TEST(Tap, SixteenBitImagesAreStretchedToEightBit) {
  Scratch dir;
  fs::create_directories(dir / "in");
  cv::Mat deep(20, 30, CV_16UC1, cv::Scalar(1000));
  deep(cv::Rect(0, 0, 10, 20)).setTo(3000);
  cv::imwrite((dir / "in/deep.png").string(), deep);
  std::ofstream(dir / "p.yaml") << "vpipe: 1\n"
                                   "source: {type: io.ImageFolder, params: {dir: \"${input}\", mode: unchanged}}\n";
  Result r = vpipe({"run", (dir / "p.yaml").string(), "-i", (dir / "in").string(), "--tap-dir", (dir / "taps").string(),
                    "--tap", "source.image", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  cv::Mat shown = read_png(dir / "taps/source.image/deep.png");
  ASSERT_EQ(shown.type(), CV_8UC1) << "16-bit in, 8-bit out";
  EXPECT_EQ(shown.at<std::uint8_t>(5, 5), 255);
  EXPECT_EQ(shown.at<std::uint8_t>(5, 25), 0);
}

// A plugin's own drawable type, including values its to_image refuses.
TEST(Tap, APluginDefinedTypeIsDrawnAndWhatCannotBeDrawnIsAWarning) {
  Scratch dir;
  std::ofstream(dir / "p.yaml")
      << "vpipe: 1\n"
         "source: {type: test.Source, params: {count: 4}}\n"
         "stages:\n"
         "  - {id: add, type: test.Add, in: {value: source.value}, params: {add: 253}}\n"
         "  - {id: fail, type: test.Fail, in: {value: add.value}, params: {on: item001}}\n"
         "  - {id: swatch, type: test.MakeSwatch, in: {value: fail.value}}\n"
         "  - {id: once, type: test.OnceSwatch}\n"
         "sinks:\n"
         "  - {type: io.JsonLines, in: {swatch: swatch.swatch}, params: {path: \"${output}/r.jsonl\"}}\n";
  Result r = vpipe({"run", (dir / "p.yaml").string(), "-o", (dir / "out").string(), "--tap", "swatch.swatch", "--tap",
                    "once.swatch"},
                   with_test_plugins());
  EXPECT_EQ(r.exit_code, 1) << "item001 failed: " << r.err;
  EXPECT_EQ(files_in(dir / "out/taps"), (std::vector<std::string>{"once.swatch/(run).png", "swatch.swatch/item000.png",
                                                                  "swatch.swatch/item002.png"}))
      << "item001 failed before the stage, item003's level 256 cannot be drawn; a once-per-run output is drawn once";
  cv::Mat patch = read_png(dir / "out/taps/swatch.swatch/item002.png");
  ASSERT_EQ(patch.type(), CV_8UC3);
  EXPECT_EQ(patch.size(), cv::Size(16, 8));
  EXPECT_EQ(patch.at<cv::Vec3b>(3, 3), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(read_png(dir / "out/taps/swatch.swatch/item000.png").at<cv::Vec3b>(0, 0), cv::Vec3b(253, 253, 253));

  std::vector<nlohmann::json> records = read_jsonl(dir / "out/r.jsonl");
  ASSERT_EQ(records.size(), 4u);
  EXPECT_EQ(records[3]["status"], "ok") << "a tap that cannot be drawn does not fail the item";
  EXPECT_EQ(records[3]["warnings"], (nlohmann::json{"tap swatch.swatch: level 256 is not a grey level"}));
  EXPECT_THAT(r.err, HasSubstr("item 'item003': tap swatch.swatch: level 256 is not a grey level"));
}

// Every wrong --tap is an error naming the pipeline file; nothing runs and nothing is written.
class TapError : public ::testing::Test {
 protected:
  Result run_with(std::vector<std::string> taps) {
    write_images(dir_ / "in", 1);
    std::vector<std::string> args{
        "run", pipeline_path("threshold_stats.yaml"), "-i", (dir_ / "in").string(), "-o", (dir_ / "out").string()};
    for (const std::string& t : taps) {
      args.push_back("--tap");
      args.push_back(t);
    }
    Result r = vpipe(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr(pipeline_path("threshold_stats.yaml") + ": error: "));
    EXPECT_THAT(r.err, HasSubstr("nothing was run"));
    EXPECT_FALSE(fs::exists(dir_ / "out")) << "nothing was written";
    return r;
  }
  Scratch dir_;
};

TEST_F(TapError, UnknownStageWithASuggestion) {
  EXPECT_THAT(run_with({"blurr.image"}).err,
              HasSubstr("error: --tap 'blurr.image': no stage 'blurr'; did you mean 'blur'?"));
}

TEST_F(TapError, UnknownOutputListsTheStagesOutputs) {
  EXPECT_THAT(run_with({"mask.img"}).err,
              HasSubstr("error: stage 'mask (image.Threshold)': --tap 'mask.img': no output 'img'; did you mean "
                        "'image'? (its outputs: image, threshold)"));
}

TEST_F(TapError, SpecWithoutADot) {
  EXPECT_THAT(run_with({"mask"}).err, HasSubstr("error: --tap 'mask': expected STAGE.PORT"));
}

TEST_F(TapError, TypeThatCannotBeDrawnIsNamedWithTheDrawableOnes) {
  std::string err = run_with({"stats.values"}).err;
  EXPECT_THAT(
      err,
      HasSubstr(
          "--tap 'stats.values': output 'values' carries vp.Measurements, which cannot be drawn (drawable types: "));
  EXPECT_THAT(err, HasSubstr("vp.Image"));
}

TEST_F(TapError, SinksHaveNoOutputs) {
  EXPECT_THAT(run_with({"sink2.image"}).err,
              HasSubstr("--tap 'sink2.image': 'sink2' is a sink, and sinks have no outputs"));
}

TEST_F(TapError, EveryWrongTapIsReported) {
  Result r = run_with({"mask", "stats.values", "mask.image"});
  EXPECT_THAT(r.err, HasSubstr("2 error(s) in --tap"));
}

TEST(Tap, WithoutOutputOrTapDirTheRunSaysWhereItWouldWrite) {
  Scratch dir;
  write_images(dir / "in", 1);
  std::ofstream(dir / "p.yaml") << "vpipe: 1\n"
                                   "source: {type: io.ImageFolder, params: {dir: \"${input}\"}}\n"
                                   "stages:\n  - {id: gray, type: image.Grayscale, in: {image: source.image}}\n";
  Result r = vpipe({"run", (dir / "p.yaml").string(), "-i", (dir / "in").string(), "--tap", "gray.image"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr((dir / "p.yaml").string() +
                               ": error: --tap needs a folder for its images: pass --tap-dir DIR, or --output DIR"));
  EXPECT_THAT(r.err, HasSubstr("nothing was run"));
  EXPECT_THAT(r.err, Not(HasSubstr("items:")));
}

}  // namespace
}  // namespace vp::test
