// How vp.Image is drawn for debug taps, and which types the registry knows to be drawable.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <vp/vp.hpp>

#include "registry/registry.hpp"

namespace vp {
namespace {

static_assert(Drawable<Image>);
static_assert(!Drawable<Measurements>);
static_assert(!Drawable<Views<Image>>);

cv::Mat drawn(const cv::Mat& pixels) {
  cv::Mat out;
  to_image(Image{pixels}, out);
  return out;
}

double min_of(const cv::Mat& m) {
  double lo = 0;
  cv::minMaxLoc(m.reshape(1), &lo, nullptr);
  return lo;
}
double max_of(const cv::Mat& m) {
  double hi = 0;
  cv::minMaxLoc(m.reshape(1), nullptr, &hi);
  return hi;
}

TEST(DrawImage, EightBitIsShownAsIs) {
  cv::Mat gray(5, 7, CV_8UC1, cv::Scalar(40)), bgr(5, 7, CV_8UC3, cv::Scalar(1, 2, 3));
  EXPECT_EQ(cv::norm(drawn(gray), gray, cv::NORM_INF), 0) << "no stretching of 8-bit values";
  cv::Mat out = drawn(bgr);
  EXPECT_EQ(out.type(), CV_8UC3);
  EXPECT_EQ(cv::norm(out, bgr, cv::NORM_INF), 0);
}

TEST(DrawImage, SixteenBitAndFloatAreStretchedToTheirRange) {
  cv::Mat deep(4, 4, CV_16UC1, cv::Scalar(1000));
  deep.at<std::uint16_t>(0, 0) = 3000;
  deep.at<std::uint16_t>(3, 3) = 2000;
  cv::Mat out = drawn(deep);
  ASSERT_EQ(out.type(), CV_8UC1);
  EXPECT_EQ(out.at<std::uint8_t>(0, 0), 255);
  EXPECT_EQ(out.at<std::uint8_t>(1, 1), 0);
  EXPECT_NEAR(out.at<std::uint8_t>(3, 3), 128, 1);

  cv::Mat real(3, 3, CV_32FC3, cv::Scalar(-1.0, 0.0, 0.5));
  out = drawn(real);
  ASSERT_EQ(out.type(), CV_8UC3);
  EXPECT_EQ(min_of(out), 0);
  EXPECT_EQ(max_of(out), 255) << "one range over all channels";

  cv::Mat half;
  cv::Mat(2, 2, CV_32FC1, cv::Scalar(2.0f)).convertTo(half, CV_16F);
  half.at<cv::float16_t>(0, 0) = cv::float16_t(4.0f);
  out = drawn(half);
  ASSERT_EQ(out.type(), CV_8UC1);
  EXPECT_EQ(out.at<std::uint8_t>(0, 0), 255);
  EXPECT_EQ(out.at<std::uint8_t>(1, 1), 0);
}

TEST(DrawImage, AlphaIsDroppedAndOtherChannelCountsShowTheFirst) {
  cv::Mat bgra(2, 3, CV_8UC4, cv::Scalar(10, 20, 30, 0));
  cv::Mat out = drawn(bgra);
  ASSERT_EQ(out.type(), CV_8UC3);
  EXPECT_EQ(out.at<cv::Vec3b>(1, 2), cv::Vec3b(10, 20, 30));

  cv::Mat two(2, 3, CV_8UC2, cv::Scalar(9, 99));
  out = drawn(two);
  ASSERT_EQ(out.type(), CV_8UC1);
  EXPECT_EQ(out.at<std::uint8_t>(0, 0), 9);

  std::vector<cv::Mat> planes;
  for (int c = 0; c < 5; ++c) planes.emplace_back(2, 3, CV_8UC1, cv::Scalar(6 + c));
  cv::Mat five;
  cv::merge(planes, five);
  out = drawn(five);
  ASSERT_EQ(out.type(), CV_8UC1);
  EXPECT_EQ(out.at<std::uint8_t>(1, 1), 6);
}

TEST(DrawImage, AnEmptyImageCannotBeDrawn) {
  cv::Mat out;
  EXPECT_THROW(to_image(Image{}, out), Error);
}

TEST(DrawImage, TheRegistryKnowsWhichBuiltInTypesAreDrawable) {
  engine::Registry r;
  EXPECT_NE(r.find_payload_type("vp.Image")->info->draw, nullptr);
  EXPECT_EQ(r.find_payload_type("vp.Measurements")->info->draw, nullptr);
  EXPECT_EQ(r.drawable_types(), std::vector<std::string>{"vp.Image"});
}

}  // namespace
}  // namespace vp
