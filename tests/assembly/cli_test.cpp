// pipelines/assembly_state.yaml from the command line on vp_make_assembly's shelf unit (its scenes
// rendered by VTK, so under xvfb-run): every scene's state against its truth, and the errors a
// user meets.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "support/cli.hpp"

namespace vp::test {
namespace {

using ::testing::HasSubstr;

const std::string kNoLeakCheck = "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\"";

class AssemblyState : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::getenv("DISPLAY") == nullptr) {
      if (std::getenv("CI") != nullptr) FAIL() << "CI needs an X server (run under xvfb-run -a)";
      GTEST_SKIP() << "no X server: run under xvfb-run -a";
    }
    const Result made = run_script(kNoLeakCheck + " " + quote(VP_TEST_MAKE_ASSEMBLY) + " " +
                                   quote((dir_ / "kit").string()) + " --scenes 6 --views 10 >\"$1\" 2>\"$2\"");
    ASSERT_EQ(made.exit_code, 0) << made.err;
  }

  Result run(const std::vector<std::string>& extra) {
    std::vector<std::string> args{"run",    pipeline_path("assembly_state.yaml"),
                                  "-i",     (dir_ / "kit/views").string(),
                                  "-o",     (dir_ / "out").string(),
                                  "--set",  "assembly=" + (dir_ / "kit/assembly.yaml").string(),
                                  "--set",  "cameras=" + (dir_ / "kit/cameras.yaml").string(),
                                  "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    return vpipe(args);
  }

  Scratch dir_;
};

// Clean silhouettes never carve a present part, so every mistake is an absent part that no view
// shows against the background (inside the unit, or in front of a box): a false positive.
TEST_F(AssemblyState, EachSceneIsAValidStateAndOnlyHiddenAbsentPartsAreWrong) {
  const Result r = run({"--set", "truth=" + (dir_ / "kit/truth.yaml").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto records = read_jsonl(dir_ / "out/results.jsonl");
  ASSERT_EQ(records.size(), 6U);
  double accuracy = 0;
  for (const nlohmann::json& rec : records) {
    const nlohmann::json& s = rec["outputs"]["state"];
    EXPECT_EQ(s["present"].size() + s["absent"].size(), 11U);
    EXPECT_TRUE(s["exact"].get<bool>());
    accuracy += s["accuracy"].get<double>() / records.size();
    const std::set<std::string> absent(s["absent"].begin(), s["absent"].end());
    for (const auto& wrong : s["misclassified"]) {
      EXPECT_FALSE(absent.count(wrong.get<std::string>())) << rec["item"] << ": present part " << wrong << " missed";
    }
  }
  std::printf("assembly accuracy over %zu scenes: %.3f\n", records.size(), accuracy);
  EXPECT_EQ(cv::imread((dir_ / "out/drawn/s00.png").string()).size(), cv::Size(480, 400)) << "the first view, drawn on";
  EXPECT_FALSE(cv::imread((dir_ / "out/evidence/s00.png").string()).empty());
  EXPECT_GE(accuracy, 0.85);
}

TEST_F(AssemblyState, BadAssemblyTruthAndCameraFilesAreNamed) {
  std::ofstream(dir_ / "bad.yaml") << "parts:\n  - {name: a, mesh: kit/parts/base.obj}\ncontacts: [[a, b]]\n";
  Result r = run({"--set", "assembly=" + (dir_ / "bad.yaml").string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("bad.yaml:3: a contact names part 'b'"));

  std::ofstream(dir_ / "truth.yaml") << "s00: [base, shelf, wardrobe]\n";
  r = run({"--set", "truth=" + (dir_ / "truth.yaml").string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("truth.yaml:1: 'wardrobe' is no part of the assembly"));

  // Cameras for the first scene's views only: the others are named.
  std::ifstream all(dir_ / "kit/cameras.yaml");
  std::ofstream some(dir_ / "some.yaml");
  for (std::string line; std::getline(all, line);) {
    if (line.find("s01_") == std::string::npos) some << line << "\n";
  }
  some.close();
  r = run({"--set", "cameras=" + (dir_ / "some.yaml").string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(slurp(dir_ / "out/results.jsonl"), HasSubstr("view 's01_v00'"));
}

// Paper 001's chain: the assembly's pose from 3D-3D correspondences with outliers (geom.RigidRansac),
// then its state. The rig is moved by a rigid transform the assembly file does not know; with the
// pose found from the pairs, every scene's state is the one found in the unmoved rig.
TEST_F(AssemblyState, APoseFromCorrespondencesPlacesTheAssembly) {
  ASSERT_EQ(run({}).exit_code, 0);
  std::map<std::string, nlohmann::json> unmoved;
  for (const nlohmann::json& rec : read_jsonl(dir_ / "out/results.jsonl")) {
    unmoved[rec["item"]] = rec["outputs"]["state"]["present"];
  }
  // The world moved by T: a camera that saw X now sees T·X, so R' = R·R_Tᵀ and t' = t − R'·t_T.
  const cv::Matx33d RT(std::cos(0.5), -std::sin(0.5), 0, std::sin(0.5), std::cos(0.5), 0, 0, 0, 1);
  const cv::Vec3d tT(1.0, 2.0, 0.5);
  std::ifstream in(dir_ / "kit/cameras.yaml");
  std::ofstream moved(dir_ / "moved.yaml");
  moved.precision(12);
  moved << "cameras:\n";
  for (std::string line; std::getline(in, line);) {
    std::vector<double> v;
    std::string name;
    const auto view = line.find("view: ");
    if (view == std::string::npos) continue;
    name = line.substr(view + 6, line.find(',', view) - view - 6);
    line = line.substr(line.find("K:"));
    for (char& c : line) {
      if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == 'e')) c = ' ';
    }
    std::istringstream numbers(line);
    for (double x; numbers >> x;) v.push_back(x);
    ASSERT_EQ(v.size(), 21U) << line;
    const cv::Matx33d R(v.data() + 9), Rm = R * RT.t();
    const cv::Vec3d t(v[18], v[19], v[20]), tm = t - Rm * tT;
    moved << "  - {view: " << name << ", K: [";
    for (int k = 0; k < 9; ++k) moved << (k ? ", " : "") << v[static_cast<std::size_t>(k)];
    moved << "], R: [";
    for (int k = 0; k < 9; ++k) moved << (k ? ", " : "") << Rm.val[k];
    moved << "], t: [" << tm[0] << ", " << tm[1] << ", " << tm[2] << "]}\n";
  }
  moved.close();
  // 120 pairs on the assembly (model frame) and where they are in the moved world; 120 more random.
  std::ofstream pairs(dir_ / "pairs.txt");
  pairs.precision(12);
  cv::RNG rng(3);
  for (int i = 0; i < 240; ++i) {
    const cv::Vec3d X(rng.uniform(-0.3, 0.3), rng.uniform(-0.16, 0.16), rng.uniform(0.0, 0.64));
    const cv::Vec3d W = i % 2 ? cv::Vec3d(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0))
                              : cv::Vec3d(RT * X + tT);
    pairs << X[0] << " " << X[1] << " " << X[2] << " " << W[0] << " " << W[1] << " " << W[2] << "\n";
  }
  pairs.close();
  std::ofstream(dir_ / "posed.yaml") << R"(vpipe: 1
name: posed_assembly_state
source: {type: io.ImageFolder, params: {dir: "${input}", group: "(.*)_v[0-9]+"}}
stages:
  - {id: cameras, type: io.Cameras, params: {file: ")" +
                                            (dir_ / "moved.yaml").string() + R"("}}
  - {id: pairs, type: geom.PointPairsFile, params: {path: ")" +
                                            (dir_ / "pairs.txt").string() + R"("}}
  - {id: pose, type: geom.RigidRansac, in: {pairs: pairs.pairs}, params: {inlier_distance: 0.002}}
  - id: each_view
    map: source.views
    stages:
      - {id: grey, type: image.Grayscale, in: {image: each_view.each}}
      - {id: silhouette, type: image.Threshold, in: {image: grey.image}, params: {threshold: 20}}
  - id: state
    type: assembly.State
    in: {silhouettes: silhouette.image, cameras: cameras.cameras, pose: pose.pose}
    params: {assembly: ")" + (dir_ / "kit/assembly.yaml").string() +
                                            R"("}
  - id: drawn
    type: assembly.Draw
    in: {views: source.views, cameras: cameras.cameras, state: state.state, pose: pose.pose}
    params: {assembly: ")" + (dir_ / "kit/assembly.yaml").string() +
                                            R"("}
sinks:
  - {type: io.JsonLines, in: {state: state.state, pose: pose.pose}, params: {path: "${output}/results.jsonl"}}
  - {type: io.ImageWriter, in: {image: drawn.image}, params: {dir: "${output}/drawn"}}
)";
  const Result r = vpipe({"run", (dir_ / "posed.yaml").string(), "-i", (dir_ / "kit/views").string(), "-o",
                          (dir_ / "posed").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto records = read_jsonl(dir_ / "posed/results.jsonl");
  ASSERT_EQ(records.size(), unmoved.size());
  for (const nlohmann::json& rec : records) {
    EXPECT_EQ(rec["outputs"]["pose"]["inliers"].get<int>(), 120) << rec["outputs"]["pose"].dump();
    EXPECT_EQ(rec["outputs"]["state"]["present"], unmoved[rec["item"]]) << rec["item"];
  }
  // The drawing places the parts by the same pose: the outlines of present parts lie on the assembly.
  const cv::Mat drawn = cv::imread((dir_ / "posed/drawn/s00.png").string());
  const cv::Mat photo = cv::imread((dir_ / "kit/views/s00_v00.png").string());
  ASSERT_EQ(drawn.size(), photo.size());
  cv::Mat green, object;
  cv::inRange(drawn, cv::Scalar(60, 180, 60), cv::Scalar(100, 220, 100), green);
  cv::inRange(photo, cv::Scalar(20, 20, 20), cv::Scalar(255, 255, 255), object);
  cv::dilate(object, object, cv::Mat(), {-1, -1}, 3);
  EXPECT_GT(cv::countNonZero(green), 200) << "outlines of present parts";
  EXPECT_GT(cv::countNonZero(green & object), 0.9 * cv::countNonZero(green)) << "outlines on the assembly";
}

}  // namespace
}  // namespace vp::test
