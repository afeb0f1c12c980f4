// End-to-end runs of the vpipe CLI on generated image folders.
#include <sys/stat.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "support/cli.hpp"

namespace vp::test {
namespace {

using ::testing::HasSubstr;

nlohmann::json without_timings(nlohmann::json j) {
  j.erase("timings_ms");
  return j;
}

TEST(Run, FolderWithACorruptImageRecordsTheErrorAndProcessesTheRest) {
  Scratch dir;
  write_images(dir / "in", 6);
  write_truncated_png(dir / "in" / "img03_corrupt.png");
  Result r = vpipe({"run", pipeline_path("threshold_stats.yaml"), "--input", (dir / "in").string(), "--output",
                    (dir / "out").string(), "--quiet"});
  EXPECT_EQ(r.exit_code, 1) << "some items failed: " << r.err;
  EXPECT_THAT(r.err, HasSubstr("item 'img03_corrupt': stage 'source (io.ImageFolder)': image '" +
                               (dir / "in/img03_corrupt.png").string() + "' is truncated"));

  std::vector<nlohmann::json> records = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(records.size(), 7u);
  EXPECT_EQ(records[3]["item"], "img03");
  EXPECT_EQ(records[4]["item"], "img03_corrupt") << "input order: sorted by file name";
  EXPECT_EQ(records[4]["status"], "error");
  EXPECT_EQ(records[4]["error"]["stage"], "source (io.ImageFolder)");
  EXPECT_THAT(records[4]["error"]["message"].get<std::string>(), HasSubstr("img03_corrupt.png"));
  for (std::size_t i : {0u, 1u, 2u, 3u, 5u, 6u}) {
    EXPECT_EQ(records[i]["status"], "ok") << i;
    double fraction = records[i]["outputs"]["mask"]["nonzero_fraction"];
    EXPECT_GT(fraction, 0.0) << "the dark disc is found";
    EXPECT_LT(fraction, 0.5);
  }
  EXPECT_EQ(records[2]["outputs"]["image"]["height"], 50) << "img02 is 50 px high";
  EXPECT_TRUE(fs::exists(dir / "out/masks/img00_mask.png"));
  EXPECT_FALSE(fs::exists(dir / "out/masks/img03_corrupt_mask.png"));
  EXPECT_FALSE(fs::exists(dir / "out/results.jsonl.partial"));
  for (const auto& e : fs::recursive_directory_iterator(dir / "out")) {
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "left behind: " << e.path();
  }
}

// Over --max-memory no item starts until those in flight finish; every item is still run.
TEST(Run, OverMaxMemoryItemsStartOnlyAsThoseInFlightFinish) {
  Scratch dir;
  write_images(dir / "in", 12);
  Result r = vpipe({"run", pipeline_path("threshold_stats.yaml"), "--input", (dir / "in").string(), "--output",
                    (dir / "out").string(), "--jobs", "2", "--max-memory", "1"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("is over --max-memory (1 MB): items start only as those in flight finish"));
  EXPECT_THAT(r.err, HasSubstr("held back for memory"));
  std::vector<nlohmann::json> records = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(records.size(), 12u);
  for (const auto& record : records) EXPECT_EQ(record["status"], "ok");
}

// libjpeg decodes a cut or damaged JPEG as far as it goes and only prints to stderr; such an image
// is an error naming it (the default, strict), or with strict: false a warning in its record, and
// nothing libjpeg says reaches stderr unattributed.
TEST(Run, ACutOrDamagedImageIsAnErrorOrAWarningNeverACleanOk) {
  Scratch dir;
  fs::create_directories(dir / "in");
  cv::Mat photo(120, 160, CV_8UC3);
  cv::randu(photo, 0, 255);
  std::vector<uchar> bytes;
  cv::imencode(".jpg", photo, bytes);
  std::ofstream(dir / "in/cut.jpg", std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size() / 2));
  ASSERT_EQ(bytes[20], 0xff) << "an APP0 of 16 bytes, then the next marker";
  bytes.insert(bytes.begin() + 20, 40, 0);
  std::ofstream(dir / "in/damaged.jpg", std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  // A PNG whose image data fails its checksum: libpng gives up, so it is an error either way.
  cv::imencode(".png", photo, bytes);
  const auto idat = std::search(bytes.begin(), bytes.end(), std::begin("IDAT"), std::end("IDAT") - 1);
  ASSERT_NE(idat, bytes.end());
  idat[4 + (idat[-4] << 24 | idat[-3] << 16 | idat[-2] << 8 | idat[-1])] ^= 0x55;
  std::ofstream(dir / "in/crc.png", std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  const std::map<std::string, std::string> said = {
      {"crc", "cannot decode image '" + (dir / "in/crc.png").string() + "': libpng: IDAT: CRC error"},
      {"cut", "image '" + (dir / "in/cut.jpg").string() + "' is truncated"},
      {"damaged",
       "image '" + (dir / "in/damaged.jpg").string() + "': Corrupt JPEG data: 40 extraneous bytes before marker 0xdb"}};
  for (bool strict : {true, false}) {
    const fs::path out = dir / (strict ? "strict" : "lenient");
    Result r = vpipe({"run", pipeline_path("threshold_stats.yaml"), "--input", (dir / "in").string(), "--output",
                      out.string(), "--quiet", "--set", std::string("source.strict=") + (strict ? "true" : "false")});
    std::vector<nlohmann::json> records = read_jsonl(out / "results.jsonl");
    ASSERT_EQ(records.size(), 3u) << r.err;
    EXPECT_EQ(r.exit_code, 1) << r.err;  // the PNG is an error either way
    for (const nlohmann::json& record : records) {
      const std::string& named = said.at(record["item"].get<std::string>());
      if (strict || record["item"] == "crc") {
        EXPECT_EQ(record["status"], "error");
        EXPECT_THAT(record["error"]["message"].get<std::string>(), HasSubstr(named));
      } else {
        EXPECT_EQ(record["status"], "ok");
        EXPECT_THAT(record["warnings"].dump(), HasSubstr(named));
      }
    }
    std::istringstream lines(r.err);
    for (std::string line; std::getline(lines, line);) {
      EXPECT_NE(line.rfind("libpng", 0), 0u) << "printed raw: " << line;
      if (line.find("JPEG") != std::string::npos) {
        EXPECT_THAT(line, HasSubstr("image '")) << "unattributed: " << line;
      }
    }
  }
}

// Entries named like images that are none were skipped without a word; the run now says which.
TEST(Run, EntriesNamedLikeImagesThatAreNoneAreNamedInAWarning) {
  Scratch dir;
  write_images(dir / "in", 2);
  fs::create_directories(dir / "in/folder.png");
  ASSERT_EQ(::mkfifo((dir / "in/pipe.png").c_str(), 0600), 0);
  fs::create_symlink(dir / "in/gone.png", dir / "in/dangling.png");
  fs::create_symlink(dir / "in/loop_b.png", dir / "in/loop_a.png");
  fs::create_symlink(dir / "in/loop_a.png", dir / "in/loop_b.png");
  Result r = vpipe({"run", pipeline_path("threshold_stats.yaml"), "--input", (dir / "in").string(), "--output",
                    (dir / "out").string(), "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("5 entries of '" + (dir / "in").string() + "' named like images are not image files"));
  for (const char* why : {"'dangling.png' (a dangling symbolic link)", "'folder.png' (a folder)",
                          "'loop_a.png' (a symbolic link loop)", "'pipe.png' (a FIFO)"}) {
    EXPECT_THAT(r.err, HasSubstr(why));
  }
  EXPECT_EQ(read_jsonl(dir / "out/results.jsonl").size(), 2u);
}

// A decompression bomb: a small JPEG whose header claims 20000 x 30000 is refused from the header,
// never decoded; a real image over a lowered limit is refused the same way.
TEST(Run, ImagesWhoseHeaderClaimsTooManyPixelsAreNotDecoded) {
  Scratch dir;
  fs::create_directories(dir / "in");
  cv::Mat photo(60, 80, CV_8UC3, cv::Scalar(90, 120, 150));
  std::vector<uchar> bytes;
  cv::imencode(".jpg", photo, bytes);
  for (std::size_t i = 2; i + 8 < bytes.size(); ++i) {  // the frame header: FF C0, length, precision, height, width
    if (bytes[i] == 0xFF && bytes[i + 1] == 0xC0) {
      bytes[i + 5] = 30000 >> 8, bytes[i + 6] = 30000 & 0xFF, bytes[i + 7] = 20000 >> 8, bytes[i + 8] = 20000 & 0xFF;
      break;
    }
  }
  std::ofstream(dir / "in/bomb.jpg", std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  Result r = vpipe({"run", pipeline_path("threshold_stats.yaml"), "--input", (dir / "in").string(), "--output",
                    (dir / "out").string(), "--quiet"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  std::vector<nlohmann::json> records = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(records.size(), 1u);
  EXPECT_THAT(records[0]["error"]["message"].get<std::string>(),
              HasSubstr("bomb.jpg' is 20000x30000 pixels by its header, over max_pixels (100000000): not decoded"));
  write_images(dir / "small", 1);
  Result lowered = vpipe({"run", pipeline_path("threshold_stats.yaml"), "--input", (dir / "small").string(), "--output",
                          (dir / "out2").string(), "--quiet", "--set", "source.max_pixels=1000"});
  EXPECT_EQ(lowered.exit_code, 1) << lowered.err;
  EXPECT_THAT(lowered.err, HasSubstr("is 64x48 pixels by its header, over max_pixels (1000)"));
}

TEST(Run, JobsBeyondFourPerCoreAreCappedWithAWarning) {
  Scratch dir;
  write_images(dir / "in", 3);
  Result r = vpipe({"run", pipeline_path("threshold_stats.yaml"), "--input", (dir / "in").string(), "--output",
                    (dir / "out").string(), "--quiet", "--jobs", "1024"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--jobs 1024 is more than 4 per core"));
  EXPECT_EQ(read_jsonl(dir / "out/results.jsonl").size(), 3u);
}

TEST(Run, OneAndTwoJobsWriteTheSameResultsInTheSameOrder) {
  Scratch dir;
  write_images(dir / "in", 16);
  for (const char* jobs : {"1", "2"}) {
    Result r = vpipe({"run", pipeline_path("threshold_stats.yaml"), "-i", (dir / "in").string(), "-o",
                      (dir / ("out" + std::string(jobs))).string(), "--jobs", jobs, "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  std::vector<nlohmann::json> one = read_jsonl(dir / "out1/results.jsonl"),
                              two = read_jsonl(dir / "out2/results.jsonl");
  ASSERT_EQ(one.size(), 16u);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) EXPECT_EQ(without_timings(one[i]), without_timings(two[i])) << i;
  EXPECT_EQ(slurp(dir / "out1/masks/img07_mask.png"), slurp(dir / "out2/masks/img07_mask.png"));
}

TEST(Run, FailFastStopsAndKeepsOnlyPartialResults) {
  Scratch dir;
  write_images(dir / "in", 40);
  write_truncated_png(dir / "in" / "img05b.png");
  Result r = vpipe({"run", pipeline_path("threshold_stats.yaml"), "-i", (dir / "in").string(), "-o",
                    (dir / "out").string(), "--fail-fast", "--jobs", "1"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("stopped at the first failure (--fail-fast)"));
  EXPECT_FALSE(fs::exists(dir / "out/results.jsonl")) << "an incomplete run leaves nothing that looks complete";
  std::vector<nlohmann::json> records = read_jsonl(dir / "out/results.jsonl.partial");
  ASSERT_EQ(records.size(), 7u) << "img00..img05, then the failure";
  EXPECT_EQ(records.back()["item"], "img05b");
}

TEST(Run, MissingInputFolderIsReportedBeforeAnythingRuns) {
  Scratch dir;
  Result r = vpipe(
      {"run", pipeline_path("threshold_stats.yaml"), "-i", (dir / "nope").string(), "-o", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("threshold_stats.yaml:9:17: error: stage 'source (io.ImageFolder)': parameter 'dir': '" +
                               (dir / "nope").string() + "' does not exist"));
  EXPECT_FALSE(fs::exists(dir / "out/results.jsonl"));
}

TEST(Run, EmptyFolderSaysWhatItLookedFor) {
  Scratch dir;
  fs::create_directories(dir / "in/sub");
  write_images(dir / "in/sub", 1);
  Result r =
      vpipe({"run", pipeline_path("threshold_stats.yaml"), "-i", (dir / "in").string(), "-o", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("no images matching '*.png;"));
  EXPECT_THAT(r.err, HasSubstr("(set recursive: true to search subfolders)"));
  Result deep = vpipe({"run", pipeline_path("threshold_stats.yaml"), "-i", (dir / "in").string(), "-o",
                       (dir / "out").string(), "--set", "source.recursive=true", "--quiet"});
  EXPECT_EQ(deep.exit_code, 0) << deep.err;
  std::vector<nlohmann::json> records = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0]["item"], "sub/img00");
  EXPECT_TRUE(fs::exists(dir / "out/masks/sub/img00_mask.png"));
}

TEST(Run, WithoutInputTheRunSaysWhichFlagIsMissing) {
  Result r = vpipe({"run", pipeline_path("threshold_stats.yaml")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("variable '${input}' has no value: pass --input DIR"));
  EXPECT_THAT(r.err, HasSubstr("nothing was run"));
}

// Runs a pipeline that groups dir/in's files into items by `_cam<N>` and writes each item's views.
Result run_views(const Scratch& dir) {
  std::ofstream(dir / "views.yaml")
      << "vpipe: 1\n"
         "source: {type: io.ImageFolder, params: {dir: \"${input}\", group: \"(.*)_cam[0-9]\"}}\n"
         "sinks:\n"
         "  - {type: io.JsonLines, in: {views: source.views}, params: {path: \"${output}/r.jsonl\"}}\n";
  return vpipe(
      {"run", (dir / "views.yaml").string(), "-i", (dir / "in").string(), "-o", (dir / "out").string(), "--quiet"});
}

TEST(Run, MultiViewItemsGroupFilesByRegex) {
  Scratch dir;
  write_images(dir / "in", 1);
  for (const char* name :
       {"chair_cam0.png", "chair_cam1.png", "table_cam0.png", "table_cam1.png", "table_cam2.png", "stray.png"}) {
    fs::copy_file(dir / "in/img00.png", dir / "in" / name);
  }
  fs::remove(dir / "in/img00.png");
  Result r = run_views(dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("1 file(s) in '" + (dir / "in").string() +
                               "' do not match group '(.*)_cam[0-9]' and are skipped (first: 'stray.png')"));
  std::vector<nlohmann::json> records = read_jsonl(dir / "out/r.jsonl");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0]["item"], "chair");
  EXPECT_EQ(records[0]["outputs"]["views"].size(), 2u);
  EXPECT_EQ(records[1]["item"], "table");
  EXPECT_EQ(records[1]["outputs"]["views"].size(), 3u);
  EXPECT_EQ(records[1]["outputs"]["views"][2]["view"], "table_cam2");
}

// Views are named by their files' stems, but two files that differ only by extension keep it, so
// that nothing named by a view (taps, per-view images) is written twice.
TEST(Run, ViewsOfOneStemKeepTheirExtensions) {
  Scratch dir;
  write_images(dir / "in", 1);
  fs::copy_file(dir / "in/img00.png", dir / "in/chair_cam0.png");
  cv::imwrite((dir / "in/chair_cam0.jpg").string(), cv::imread((dir / "in/img00.png").string()));
  fs::remove(dir / "in/img00.png");
  Result r = run_views(dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<nlohmann::json> records = read_jsonl(dir / "out/r.jsonl");
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0]["outputs"]["views"][0]["view"], "chair_cam0.jpg");
  EXPECT_EQ(records[0]["outputs"]["views"][1]["view"], "chair_cam0.png");
}

// a.png and a.jpg keep their extensions, and so then does a.png.png, whose stem is a.png: one
// record each (the run was refused, "listed item 'a.png' twice").
TEST(Run, FilesWhoseKeysWouldCollideEachGetTheirOwn) {
  Scratch dir;
  write_images(dir / "in", 1);
  for (const char* name : {"a.png", "a.png.png", "b.png"}) fs::copy_file(dir / "in/img00.png", dir / "in" / name);
  cv::imwrite((dir / "in/a.jpg").string(), cv::imread((dir / "in/img00.png").string()));
  fs::remove(dir / "in/img00.png");
  Result r = vpipe({"run", pipeline_path("threshold_stats.yaml"), "-i", (dir / "in").string(), "-o",
                    (dir / "out").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::set<std::string> keys;
  for (const nlohmann::json& record : read_jsonl(dir / "out/results.jsonl")) keys.insert(record["item"]);
  EXPECT_EQ(keys, (std::set<std::string>{"a.jpg", "a.png", "a.png.png", "b"}));
}

// A file name that is not UTF-8 gets a key that is ("\xff" for the byte), the same in every run,
// so --resume finds its record (it was written mangled, and the item ran again).
TEST(Run, ANameThatIsNotUtf8HasAStableKeyThatResumeFinds) {
  Scratch dir;
  write_images(dir / "in", 1);
  fs::rename(dir / "in/img00.png", dir / "in" / "caf\xe9\xff.png");
  fs::copy_file(dir / "in" / "caf\xe9\xff.png", dir / "in" / "back\\slash.png");
  std::vector<std::string> args{
      "run", pipeline_path("threshold_stats.yaml"), "-i", (dir / "in").string(), "-o", (dir / "out").string()};
  Result first = vpipe(args);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  std::set<std::string> keys;
  for (const nlohmann::json& record : read_jsonl(dir / "out/results.jsonl")) keys.insert(record["item"]);
  EXPECT_EQ(keys, (std::set<std::string>{"back\\\\slash", "caf\\xe9\\xff"}));
  EXPECT_TRUE(fs::exists(dir / "out/masks/caf\\xe9\\xff_mask.png"));
  args.push_back("--resume");
  Result again = vpipe(args);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.err, HasSubstr("2 items: 0 ok, 0 failed, 2 already done"));
}

// The folders named another way (a trailing slash, a "./") are the same run to --resume.
TEST(Run, AResumeNamingTheSameFoldersDifferentlyIsTheSameRun) {
  Scratch dir;
  write_images(dir / "in", 2);
  Result first = vpipe({"run", pipeline_path("threshold_stats.yaml"), "-i", (dir / "in").string(), "-o",
                        (dir / "out").string(), "--quiet"});
  ASSERT_EQ(first.exit_code, 0) << first.err;
  Result again = vpipe({"run", pipeline_path("threshold_stats.yaml"), "-i", (dir / "./in/").string(), "-o",
                        (dir / "out/").string(), "--resume"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.err, HasSubstr("2 items: 0 ok, 0 failed, 2 already done"));
}

TEST(Run, TraceIsChromeTraceJsonWithEveryStage) {
  Scratch dir;
  write_images(dir / "in", 3);
  Result r = vpipe({"run", pipeline_path("threshold_stats.yaml"), "-i", (dir / "in").string(), "-o",
                    (dir / "out").string(), "--trace", (dir / "trace.json").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json trace = nlohmann::json::parse(slurp(dir / "trace.json"));
  ASSERT_EQ(trace["traceEvents"].size(), 3u * 5u) << "3 items x 5 stages";
  std::set<std::string> names;
  for (const auto& e : trace["traceEvents"]) {
    names.insert(e["name"].get<std::string>());
    EXPECT_EQ(e["ph"], "X");
    EXPECT_GE(e["dur"].get<double>(), 0.0);
  }
  EXPECT_EQ(names, (std::set<std::string>{"source", "gray", "blur", "mask", "stats"}));
}

TEST(Run, SetOverridesAStageParameter) {
  Scratch dir;
  write_images(dir / "in", 2);
  Result r = vpipe({"run", pipeline_path("threshold_stats.yaml"), "-i", (dir / "in").string(), "-o",
                    (dir / "out").string(), "--set", "mask.mode=binary", "--set", "mask.threshold=250", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<nlohmann::json> records = read_jsonl(dir / "out/results.jsonl");
  EXPECT_EQ(records[0]["outputs"]["threshold"]["threshold"], 250);
  Result bad =
      vpipe({"run", pipeline_path("threshold_stats.yaml"), "-i", (dir / "in").string(), "--set", "mask.treshold=2"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("unknown parameter 'treshold'; did you mean 'threshold'?"));
}

TEST(Run, ExistingResultsAreReplacedOnlyWhenTheNewRunCompletes) {
  Scratch dir;
  write_images(dir / "in", 2);
  std::vector<std::string> args{
      "run",    pipeline_path("threshold_stats.yaml"), "-i", (dir / "in").string(), "-o", (dir / "out").string(),
      "--quiet"};
  ASSERT_EQ(vpipe(args).exit_code, 0);
  std::string before = slurp(dir / "out/results.jsonl");

  write_images(dir / "in", 3);
  write_truncated_png(dir / "in/img01b.png");
  std::vector<std::string> stopping = args;
  stopping.push_back("--fail-fast");
  ASSERT_EQ(vpipe(stopping).exit_code, 1);
  EXPECT_EQ(slurp(dir / "out/results.jsonl"), before) << "an incomplete run does not touch the complete results";
  EXPECT_TRUE(fs::exists(dir / "out/results.jsonl.partial"));

  fs::remove(dir / "in/img01b.png");
  ASSERT_EQ(vpipe(args).exit_code, 0);
  EXPECT_EQ(read_jsonl(dir / "out/results.jsonl").size(), 3u);
  EXPECT_FALSE(fs::exists(dir / "out/results.jsonl.partial"));
}

TEST(Run, SymlinkedFoldersStayInsideTheOutputAndLoopsEnd) {
  Scratch dir;
  write_images(dir / "elsewhere", 1);
  write_images(dir / "in", 1);
  fs::create_directory_symlink(dir / "elsewhere", dir / "in/linked");
  fs::create_directory_symlink(dir / "in", dir / "in/loop");
  Result r = vpipe({"run", pipeline_path("threshold_stats.yaml"), "-i", (dir / "in").string(), "-o",
                    (dir / "out").string(), "--set", "source.recursive=true", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<nlohmann::json> records = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0]["item"], "img00");
  EXPECT_EQ(records[1]["item"], "linked/img00");
  EXPECT_TRUE(fs::exists(dir / "out/masks/linked/img00_mask.png"));
  EXPECT_FALSE(fs::exists(dir / "elsewhere_mask.png"));
}

TEST(Run, AnImageSinkFailureFailsTheItemAndTheRecordSaysWhy) {
  Scratch dir;
  std::ofstream(dir / "p.yaml")
      << "vpipe: 1\n"
         "source: {type: test.Source, params: {count: 3}}\n"
         "stages:\n  - {id: empty, type: test.ImageOut}\n"
         "sinks:\n"
         "  - {type: io.JsonLines, in: {}, params: {path: \"${output}/r.jsonl\"}}\n"
         "  - {type: io.ImageWriter, in: {image: empty.image}, params: {dir: \"${output}/img\"}}\n";
  Result r = vpipe({"run", (dir / "p.yaml").string(), "-o", (dir / "out").string(), "--quiet"}, with_test_plugins());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  std::vector<nlohmann::json> records = read_jsonl(dir / "out/r.jsonl");
  ASSERT_EQ(records.size(), 3u) << "the run went on";
  EXPECT_EQ(records[0]["status"], "error") << "written after the image sink, whatever the order in the file";
  EXPECT_EQ(records[0]["error"]["stage"], "sink2 (io.ImageWriter)");
  EXPECT_EQ(records[0]["error"]["message"], "the image of item 'item000' is empty; nothing to write");
}

// Photos, not the edge maps and templates beside them: .pgm/.ppm are not listed by default.
TEST(Run, TheFolderSourceListsPhotosByDefault) {
  Scratch dir;
  write_images(dir / "in", 2);
  cv::imwrite((dir / "in/img00_edges.pgm").string(), cv::Mat::zeros(8, 8, CV_8UC1));
  Result r = vpipe({"run", pipeline_path("threshold_stats.yaml"), "-i", (dir / "in").string(), "-o",
                    (dir / "out").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<nlohmann::json> records = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0]["item"], "img00");
  EXPECT_EQ(records[1]["item"], "img01");
}

// Several folders, or chosen files: a list file, one image or folder per line, relative to it.
TEST(Run, TheFolderSourceReadsAListFile) {
  Scratch dir;
  write_images(dir / "a", 2);
  write_images(dir / "b", 1);
  std::ofstream(dir / "list.txt") << "# the photos of this run\na\n\nb/img00.png   \n";
  Result r = vpipe({"run", pipeline_path("threshold_stats.yaml"), "-i", (dir / "list.txt").string(), "-o",
                    (dir / "out").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<nlohmann::json> records = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[0]["item"], "a/img00");
  EXPECT_EQ(records[1]["item"], "a/img01");
  EXPECT_EQ(records[2]["item"], "b/img00");
  std::ofstream(dir / "bad.txt") << "a\nmissing.png\n";
  Result bad = vpipe({"run", pipeline_path("threshold_stats.yaml"), "-i", (dir / "bad.txt").string(), "-o",
                      (dir / "out2").string(), "--quiet"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr((dir / "bad.txt").string() + ":2: 'missing.png' is neither an image nor a folder"));
}

TEST(Run, AFolderGivenAsThePipelineIsNamedAsOne) {
  Scratch dir;
  fs::create_directories(dir / "pipelines");
  Result r = vpipe({"run", (dir / "pipelines").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr((dir / "pipelines").string() + ": error: is a folder, not a pipeline file"));
}

// image.Resize's longest_side keeps the aspect ratio whichever side is the longer.
TEST(Run, ResizeToALongestSideKeepsTheAspectRatio) {
  Scratch dir;
  fs::create_directories(dir / "in");
  cv::imwrite((dir / "in/wide.png").string(), cv::Mat(20, 80, CV_8UC3, cv::Scalar(10, 20, 30)));
  cv::imwrite((dir / "in/tall.png").string(), cv::Mat(90, 30, CV_8UC1, cv::Scalar(7)));
  std::ofstream(dir / "resize.yaml") << R"(vpipe: 1
name: resize
source: {type: io.ImageFolder, params: {dir: "${input}"}}
stages:
  - {id: small, type: image.Resize, in: {image: source.image}, params: {longest_side: 40}}
sinks:
  - {type: io.ImageWriter, in: {image: small.image}, params: {dir: "${output}"}}
)";
  Result r = vpipe(
      {"run", (dir / "resize.yaml").string(), "-i", (dir / "in").string(), "-o", (dir / "out").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(cv::imread((dir / "out/wide.png").string()).size(), cv::Size(40, 10));
  EXPECT_EQ(cv::imread((dir / "out/tall.png").string()).size(), cv::Size(13, 40));
}

}  // namespace
}  // namespace vp::test
