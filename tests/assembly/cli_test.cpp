// pipelines/assembly_state.yaml from the command line on vp_make_assembly's shelf unit (its scenes
// rendered by VTK, so under xvfb-run): every scene's state against its truth, and the errors a
// user meets.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <set>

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

}  // namespace
}  // namespace vp::test
