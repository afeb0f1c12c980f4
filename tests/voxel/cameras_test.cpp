// io.Cameras' reader: the three formats, and every way a camera can be wrong named with its file,
// line and view.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cameras_file.hpp"

namespace vp::io {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class CameraFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vp_cameras_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  std::string error_of(const fs::path& file) {
    try {
      read_cameras(file);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

constexpr const char* kK = "1500 0 320 0 1500 240 0 0 1";
constexpr const char* kR = "0 1 0 -1 0 0 0 0 1";  // a quarter turn about z

TEST_F(CameraFiles, MiddleburyLinesBecomeCamerasNamedByTheirImagesStem) {
  const fs::path f = write("rig_par.txt", std::string("2\nv0001.png ") + kK + " 1 0 0 0 1 0 0 0 1 0.1 0.2 0.6\n" +
                                              "v0002.png " + kK + " " + kR + " -0.1 0 0.5\n");
  const Cameras c = read_cameras(f);
  ASSERT_EQ(c.cameras.size(), 2u);
  EXPECT_EQ(c.cameras[0].view, "v0001");
  EXPECT_EQ(c.cameras[1].view, "v0002");
  EXPECT_DOUBLE_EQ(c.cameras[1].R(0, 1), 1);
  EXPECT_DOUBLE_EQ(c.cameras[0].t[2], 0.6);
  // The projection is K·(R·X + t).
  const cv::Vec3d X(0.01, -0.02, 0.03);
  const cv::Vec3d want = c.cameras[1].K * (c.cameras[1].R * X + c.cameras[1].t);
  const cv::Vec3d got = c.cameras[1].projection() * cv::Vec4d(X[0], X[1], X[2], 1);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], 1e-9);
  EXPECT_NEAR(cv::norm(c.cameras[1].R * c.cameras[1].centre() + c.cameras[1].t), 0, 1e-12);
}

TEST_F(CameraFiles, YamlAndBopFilesAreRead) {
  const fs::path y =
      write("rig.yaml", std::string("cameras:\n  - {view: front, K: [") +
                            "1500, 0, 320, 0, 1500, 240, 0, 0, 1], R: [1, 0, 0, 0, 1, 0, 0, 0, 1], t: [0, 0, 1]}\n");
  EXPECT_EQ(read_cameras(y).cameras.at(0).view, "front");
  const fs::path b =
      write("scene_camera.json",
            R"({"3": {"cam_K": [572.4, 0.0, 325.3, 0.0, 573.6, 242.0, 0.0, 0.0, 1.0], "depth_scale": 0.1},
                               "8": {"cam_K": [572.4, 0.0, 325.3, 0.0, 573.6, 242.0, 0.0, 0.0, 1.0],
                                     "cam_R_w2c": [1, 0, 0, 0, 1, 0, 0, 0, 1], "cam_t_w2c": [0, 0, 500]}})");
  const Cameras c = read_cameras(b);
  ASSERT_EQ(c.cameras.size(), 2u);
  EXPECT_EQ(c.cameras[0].view, "000003");
  EXPECT_DOUBLE_EQ(c.cameras[1].t[2], 500);
}

TEST_F(CameraFiles, BadCamerasAreNamedWithTheirFileLineAndView) {
  auto line = [&](const std::string& K, const std::string& R) {
    return write("bad_par.txt", "1\nv7.png " + K + " " + R + " 0 0 1\n");
  };
  EXPECT_THAT(error_of(line("1500 0 320 5 1500 240 0 0 1", kR)),
              HasSubstr("bad_par.txt:2: view 'v7': K is not upper triangular"));
  EXPECT_THAT(error_of(line("0 0 320 0 1500 240 0 0 1", kR)), HasSubstr("focal lengths must be positive"));
  EXPECT_THAT(error_of(line(kK, "1 0 0 0 2 0 0 0 1")), HasSubstr("R is not orthonormal"));
  EXPECT_THAT(error_of(line(kK, "1 0 0 0 1 0 0 0 -1")), HasSubstr("reflection"));
  EXPECT_THAT(error_of(write("nan.yaml",
                             "cameras:\n  - {view: a, K: [1, 0, 0, 0, 1, 0, 0, 0, 1], R: [1, 0, 0, 0, 1, 0, 0, 0, "
                             ".nan], t: [0, 0, 1]}\n")),
              HasSubstr("nan.yaml:2: view 'a': K and R must be finite numbers"));
  EXPECT_THAT(error_of(write("short_par.txt", std::string("1\nv1.png ") + kK + " 1 0 0\n")),
              HasSubstr("short_par.txt:2: a camera line is"));
  EXPECT_THAT(error_of(write("count_par.txt", std::string("3\nv1.png ") + kK + " " + kR + " 0 0 1\n")),
              HasSubstr("announces 3 cameras but holds 1"));
  EXPECT_THAT(error_of(write("twice_par.txt", std::string("2\nv1.png ") + kK + " " + kR + " 0 0 1\nv1.png " + kK + " " +
                                                  kR + " 0 0 1\n")),
              HasSubstr("twice_par.txt:3: view 'v1' has a camera already"));
  EXPECT_THAT(error_of(write("broken.yaml", "cameras: [ {view: a, K: [1, 2\n")), HasSubstr("broken.yaml:"));
  EXPECT_THAT(error_of(write("nok.yaml", "cameras:\n  - {view: a, K: [1, 0], R: [1,0,0,0,1,0,0,0,1], t: [0,0,1]}\n")),
              HasSubstr("nok.yaml:2: K must be 9 numbers"));
  EXPECT_THAT(error_of(write("rig.cams", "1\n")), HasSubstr("no known camera format"));
  EXPECT_THAT(error_of(dir_ / "missing_par.txt"), HasSubstr("does not exist"));
  // A moving camera's translation without its rotation (yaml-cpp throws its own error for the mark
  // of a key that is not there, which must not escape).
  EXPECT_THAT(error_of(write("half.json", R"({"3": {"cam_K": [1500, 0, 320, 0, 1500, 240, 0, 0, 1],
                                                    "cam_t_w2c": [0, 0, 1]}})")),
              HasSubstr("half.json:1: cam_R_w2c must be 9 numbers"));
  // A frame id that is a list: yaml-cpp's conversion error, named with the file.
  EXPECT_THAT(error_of(write("odd.json", "{[1, 2]: {cam_K: [1, 0, 0, 0, 1, 0, 0, 0, 1]}}\n")),
              HasSubstr("camera file "));
}

TEST_F(CameraFiles, BopGroundTruthPosesAreReadAndChecked) {
  const std::vector<ObjectPose> poses = read_object_poses(write("scene_gt.json", R"({
  "3": [{"cam_R_m2c": [0, 1, 0, -1, 0, 0, 0, 0, 1], "cam_t_m2c": [10, -20, 900], "obj_id": 5},
        {"cam_R_m2c": [1, 0, 0, 0, 1, 0, 0, 0, 1], "cam_t_m2c": [0, 0, 800], "obj_id": 8}],
  "17": [{"cam_R_m2c": [1, 0, 0, 0, 1, 0, 0, 0, 1], "cam_t_m2c": [1, 2, 3], "obj_id": 5}]})"));
  ASSERT_EQ(poses.size(), 3U);
  EXPECT_EQ(poses[0].view, "000003");
  EXPECT_EQ(poses[0].object, 5);
  EXPECT_EQ(poses[0].R(0, 1), 1);
  EXPECT_EQ(poses[0].t[2], 900);
  EXPECT_EQ(poses[1].object, 8);
  EXPECT_EQ(poses[2].view, "000017");

  auto error = [&](const std::string& text) {
    try {
      read_object_poses(write("bad_gt.json", text));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(error(R"({"3": [{"cam_R_m2c": [1, 0, 0, 0, 1, 0, 0, 0, -1], "cam_t_m2c": [0, 0, 1], "obj_id": 1}]})"),
              HasSubstr("bad_gt.json:1: frame 000003, object 1: R is a reflection"));
  EXPECT_THAT(error(R"({"3": [{"cam_R_m2c": [1, 0, 0, 0, 1, 0, 0, 0, 1], "cam_t_m2c": [0, 0, 1], "obj_id": 0}]})"),
              HasSubstr("obj_id must be positive"));
  EXPECT_THAT(error("{\"3\": [{\"obj_id\": 2,\n  \"cam_t_m2c\": [0, 0, 1]}]}"), HasSubstr("bad_gt.json:1: cam_R_m2c"));
  EXPECT_THAT(error(R"({"x": []})"), HasSubstr("frame id 'x' is not a whole number"));
  EXPECT_THAT(error(R"({"3abc": []})"), HasSubstr("frame id '3abc' is not a whole number"));
  EXPECT_THAT(error(R"({"-3": []})"), HasSubstr("frame id '-3' is not a whole number"));
  EXPECT_THAT(error(R"({"3": {"obj_id": 1}})"), HasSubstr("frame 000003 must list its objects"));
}

}  // namespace
}  // namespace vp::io
