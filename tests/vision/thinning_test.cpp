// The sparse Zhang-Suen thinning against OpenCV's (cv::ximgproc::thinning) as the oracle.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include "thinning.hpp"

namespace vp::edges {
namespace {

void expect_same_as_opencv(const cv::Mat& binary, const std::string& what) {
  cv::Mat expected;
  cv::ximgproc::thinning(binary, expected, cv::ximgproc::THINNING_ZHANGSUEN);
  const cv::Mat ours = zhang_suen_thinning(binary);
  ASSERT_EQ(ours.type(), CV_8UC1);
  EXPECT_EQ(cv::countNonZero(ours != expected), 0) << what;
}

TEST(Thinning, MatchesOpenCVOnBlobsLinesAndNoise) {
  cv::RNG rng(3);
  for (int i = 0; i < 30; ++i) {
    cv::Mat image = cv::Mat::zeros(rng.uniform(3, 120), rng.uniform(3, 120), CV_8U);
    for (int s = 0; s < 8; ++s) {
      const cv::Point a(rng.uniform(-5, image.cols + 5), rng.uniform(-5, image.rows + 5));
      const cv::Point b(rng.uniform(-5, image.cols + 5), rng.uniform(-5, image.rows + 5));
      if (s % 3 == 0)
        cv::circle(image, a, rng.uniform(1, 30), 255, rng.uniform(-1, 8));
      else
        cv::line(image, a, b, 255, rng.uniform(1, 9));
    }
    for (std::size_t n = 0; n < image.total() / 50; ++n)
      image.at<uchar>(rng.uniform(0, image.rows), rng.uniform(0, image.cols)) = 255;
    expect_same_as_opencv(image, "random drawing " + std::to_string(i));
  }
  expect_same_as_opencv(cv::Mat(40, 40, CV_8U, cv::Scalar(255)), "all ink: the border stays");
  expect_same_as_opencv(cv::Mat::zeros(40, 40, CV_8U), "no ink");
}

TEST(Thinning, ThickLineBecomesOnePixelWide) {
  cv::Mat image = cv::Mat::zeros(50, 100, CV_8U);
  cv::line(image, {10, 25}, {90, 25}, 255, 7);
  const cv::Mat thin = zhang_suen_thinning(image);
  for (int x = 20; x < 80; ++x) EXPECT_EQ(cv::countNonZero(thin.col(x)), 1) << "column " << x;
}

}  // namespace
}  // namespace vp::edges
