// dnn.Feature's kernel on a network the test writes with Debian's python3-onnx (tiny_network.hpp),
// checked pixel by pixel against OpenCV's filters.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <vp/error.hpp>

#include "onnx_feature.hpp"
#include "tiny_network.hpp"

namespace vp::dnn {
namespace {

namespace fs = std::filesystem;

OnnxSettings settings(std::string model) {
  OnnxSettings s;
  s.model = std::move(model);
  return s;
}

class Onnx : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vp_onnx_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    python_ = test::python_with_onnx();
    if (python_.empty()) {
      if (std::getenv("CI") != nullptr) FAIL() << "CI needs python3-onnx to write the test's network";
      GTEST_SKIP() << "no python3 with onnx (apt-get install python3-onnx)";
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string model(int input_channels) {
    const fs::path file = dir_ / ("tiny_" + std::to_string(input_channels) + ".onnx");
    EXPECT_TRUE(test::write_tiny_network(python_, file, input_channels, dir_));
    return file.string();
  }

  fs::path dir_;
  std::string python_;
};

TEST_F(Onnx, TheNetworksChannelsAreItsFiltersOnTheImagesPixels) {
  cv::Mat image(30, 40, CV_8UC3);
  cv::randu(image, 0, 256);
  OnnxFeature run({model(3), {}, 1.0 / 255, {}, false, ""});
  const cv::Mat f = run(image);
  ASSERT_EQ(f.size(), image.size());
  ASSERT_EQ(f.type(), CV_32FC2);
  // The last input channel is R (BGR, not swapped); its difference with zeros beyond the border.
  cv::Mat red;
  cv::extractChannel(image, red, 2);
  red.convertTo(red, CV_32F, 1.0 / 255);
  cv::Mat difference;
  cv::filter2D(red, difference, CV_32F, cv::Matx13f(-1, 0, 1), {-1, -1}, 0.5, cv::BORDER_CONSTANT);
  double worst = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec2f v = f.at<cv::Vec2f>(y, x);
      worst = std::max(worst, std::abs(v[0] - image.at<cv::Vec3b>(y, x)[0] / 255.0));
      worst = std::max(worst, static_cast<double>(std::abs(v[1] - difference.at<float>(y, x))));
    }
  }
  EXPECT_LT(worst, 1e-5);
}

TEST_F(Onnx, AnInputSizeIsResizedBackAndGreyImagesFeedOneChannel) {
  cv::Mat grey(30, 40, CV_8U);
  cv::randu(grey, 0, 256);
  OnnxFeature run({model(1), {20, 15}, 1.0 / 255, {}, false, ""});
  const cv::Mat f = run(grey);
  EXPECT_EQ(f.size(), grey.size());
  EXPECT_EQ(f.channels(), 2);
  // A constant image stays constant through the identity channel, at any input size.
  const cv::Mat flat = run(cv::Mat(30, 40, CV_8U, cv::Scalar(51)));
  cv::Mat identity;
  cv::extractChannel(flat, identity, 0);
  double lo = 0, hi = 0;
  cv::minMaxLoc(identity(cv::Rect(2, 2, 36, 26)), &lo, &hi);
  EXPECT_NEAR(lo, 0.2, 1e-5);
  EXPECT_NEAR(hi, 0.2, 1e-5);
}

TEST_F(Onnx, BadModelsAndImagesAreErrorsNamingTheModel) {
  std::ofstream(dir_ / "not.onnx") << "this is not a network\n";
  try {
    OnnxFeature(settings((dir_ / "not.onnx").string()));
    ADD_FAILURE() << "a text file read as a network";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("not.onnx: OpenCV cannot read it"));
  }
  EXPECT_THROW(OnnxFeature(settings((dir_ / "missing.onnx").string())), Error);
  OnnxFeature run(settings(model(3)));
  EXPECT_THROW(run(cv::Mat(10, 10, CV_16UC3, cv::Scalar(0))), Error);
  // A grey image into a network that wants three channels: OpenCV's error, named.
  try {
    run(cv::Mat(10, 10, CV_8U, cv::Scalar(0)));
    ADD_FAILURE() << "one channel fed to a three-channel network";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("the network failed on a 10x10 image"));
  }
}

}  // namespace
}  // namespace vp::dnn
