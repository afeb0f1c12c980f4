// The edges plugin's kernels: input conversion, Canny with orientations, line art.
#include <gtest/gtest.h>

#include <numbers>
#include <opencv2/imgproc.hpp>
#include <vp/error.hpp>

#include "canny.hpp"
#include "gray8.hpp"
#include "line_art.hpp"

namespace vp::edges {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// Smallest difference between two orientations, modulo π.
float orientation_error(float a, float b) {
  float d = std::fmod(std::abs(a - b), kPi);
  return std::min(d, kPi - d);
}

cv::Mat rectangle_photo() {
  cv::Mat image(120, 160, CV_8UC3, cv::Scalar(30, 30, 30));
  cv::rectangle(image, cv::Rect(40, 30, 80, 60), cv::Scalar(200, 180, 160), cv::FILLED);
  return image;
}

TEST(Gray8, AcceptsTheDocumentedLayoutsAndNamesTheOthers) {
  const cv::Mat colour = rectangle_photo();
  cv::Mat gray;
  cv::cvtColor(colour, gray, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::norm(to_gray8(colour), gray, cv::NORM_INF), 0);
  cv::Mat bgra;
  cv::cvtColor(colour, bgra, cv::COLOR_BGR2BGRA);
  EXPECT_EQ(cv::norm(to_gray8(bgra), gray, cv::NORM_INF), 0);
  cv::Mat wide;
  gray.convertTo(wide, CV_16U, 257);
  EXPECT_EQ(cv::norm(to_gray8(wide), gray, cv::NORM_INF), 0) << "16-bit is scaled to 8 bits";
  cv::Mat unit;
  gray.convertTo(unit, CV_32F, 1.0 / 255);
  EXPECT_LE(cv::norm(to_gray8(unit), gray, cv::NORM_INF), 1) << "float is 0..1";

  EXPECT_THROW(to_gray8(cv::Mat()), Error);
  try {
    to_gray8(cv::Mat(4, 4, CV_8UC2, cv::Scalar(1, 2)));
    FAIL() << "2 channels accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("2-channel"), std::string::npos) << e.what();
  }
  try {
    to_gray8(cv::Mat(4, 4, CV_64F, cv::Scalar(0.5)));
    FAIL() << "64F accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("depth 64F"), std::string::npos) << e.what();
  }
}

TEST(Canny, FindsTheRectangleWithTangentOrientations) {
  cv::Mat gray = to_gray8(rectangle_photo());
  CannyResult r = canny_edges(gray, {});
  ASSERT_EQ(r.map.edges.size(), gray.size());
  ASSERT_EQ(r.map.orientation.type(), CV_32F);
  int horizontal = 0, vertical = 0, off = 0;
  for (int y = 0; y < gray.rows; ++y) {
    for (int x = 0; x < gray.cols; ++x) {
      if (r.map.edges.at<uchar>(y, x) == 0) continue;
      const float a = r.map.orientation.at<float>(y, x);
      ASSERT_GE(a, 0.0F);
      ASSERT_LT(a, kPi);
      const bool near_top_bottom = (std::abs(y - 30) <= 1 || std::abs(y - 89) <= 1) && x > 45 && x < 115;
      const bool near_sides = (std::abs(x - 40) <= 1 || std::abs(x - 119) <= 1) && y > 35 && y < 85;
      if (near_top_bottom)
        horizontal += orientation_error(a, 0) < 0.05F;
      else if (near_sides)
        vertical += orientation_error(a, kPi / 2) < 0.05F;
      else if (std::min({std::abs(y - 30), std::abs(y - 89), std::abs(x - 40), std::abs(x - 119)}) > 3)
        ++off;
    }
  }
  EXPECT_GE(horizontal, 2 * 65) << "top and bottom sides, oriented along x";
  EXPECT_GE(vertical, 2 * 45) << "left and right sides, oriented along y";
  EXPECT_EQ(off, 0) << "edge pixels away from the rectangle's sides";
}

TEST(Canny, OrientationFollowsARotatedLine) {
  for (double degrees : {0.0, 20.0, 45.0, 70.0, 110.0, 160.0}) {
    cv::Mat image(200, 200, CV_8U, cv::Scalar(20));
    const double a = degrees * std::numbers::pi / 180;
    const cv::Point2d c(100, 100), d(std::cos(a), std::sin(a)), n(-d.y, d.x);
    // A half-plane whose boundary runs along d through the centre.
    std::vector<cv::Point> half{c + 300 * d, c + 300 * d + 300 * n, c - 300 * d + 300 * n, c - 300 * d};
    cv::fillConvexPoly(image, half, 220, cv::LINE_AA);
    CannyResult r = canny_edges(image, {});
    int near = 0, agree = 0;
    for (int y = 60; y < 140; ++y) {
      for (int x = 60; x < 140; ++x) {
        if (r.map.edges.at<uchar>(y, x) == 0) continue;
        ++near;
        agree += orientation_error(r.map.orientation.at<float>(y, x), static_cast<float>(a)) < 0.1F;
      }
    }
    ASSERT_GT(near, 50) << degrees << " deg";
    EXPECT_GE(agree, near * 9 / 10) << degrees << " deg";
  }
}

TEST(Canny, AutoThresholdFollowsTheMedian) {
  cv::Mat gray = to_gray8(rectangle_photo());
  CannySettings s;
  s.auto_threshold = true;
  CannyResult r = canny_edges(gray, s);
  const int m = median_level(gray);
  EXPECT_EQ(m, 30) << "the background covers most of the image";
  EXPECT_DOUBLE_EQ(r.low, 0.67 * m);
  EXPECT_DOUBLE_EQ(r.high, 1.33 * m);
  EXPECT_GT(cv::countNonZero(r.map.edges), 200);
}

TEST(Canny, MedianFilterRemovesSaltAndPepper) {
  cv::Mat gray(100, 100, CV_8U, cv::Scalar(128));
  cv::RNG rng(7);
  for (int i = 0; i < 300; ++i)
    gray.at<uchar>(rng.uniform(0, 100), rng.uniform(0, 100)) = rng.uniform(0, 2) != 0 ? 255 : 0;
  CannySettings s;
  s.sigma = 0;
  EXPECT_GT(cv::countNonZero(canny_edges(gray, s).map.edges), 300) << "noise alone makes edges";
  s.median_ksize = 3;
  EXPECT_EQ(cv::countNonZero(canny_edges(gray, s).map.edges), 0) << "the median filter removes isolated pixels";
}

// A blue square on a grey of the same brightness: no grey-level edge, but the blue channel's.
TEST(Canny, ColourGradientsFindAnEdgeOfHueAlone) {
  cv::Mat image(100, 100, CV_8UC3, cv::Scalar(120, 120, 120));
  cv::rectangle(image, cv::Rect(30, 30, 40, 40), cv::Scalar(255, 114, 80), cv::FILLED);  // BGR
  cv::Mat gray = to_gray8(image);
  ASSERT_LE(std::abs(gray.at<uchar>(50, 50) - gray.at<uchar>(5, 5)), 3) << "the test needs an isoluminant square";
  const CannySettings s;
  EXPECT_EQ(cv::countNonZero(canny_edges(gray, s).map.edges), 0);
  const CannyResult colour = canny_edges(to_8bit(image), s);
  EXPECT_GT(cv::countNonZero(colour.map.edges), 4 * 35) << "the square's four sides";
  // The orientations come from the channel that made the edge: along each side.
  EXPECT_EQ(colour.map.edges.at<uchar>(50, 30) | colour.map.edges.at<uchar>(50, 29), 255);
  const float left = colour.map.edges.at<uchar>(50, 30) ? colour.map.orientation.at<float>(50, 30)
                                                        : colour.map.orientation.at<float>(50, 29);
  EXPECT_LT(orientation_error(left, kPi / 2), 0.1f) << "a vertical side";
}

TEST(Canny, UniformImagesHaveNoEdges) {
  for (uchar level : {0, 255}) {
    CannySettings s;
    s.auto_threshold = true;
    CannyResult r = canny_edges(cv::Mat(50, 70, CV_8U, cv::Scalar(level)), s);
    EXPECT_EQ(cv::countNonZero(r.map.edges), 0);
    EXPECT_EQ(r.map.orientation.size(), cv::Size(70, 50));
  }
}

TEST(LineArt, ThickLinesBecomeOnePixelWideAndOrientedAlongTheLine) {
  cv::Mat page(200, 200, CV_8U, cv::Scalar(255));
  cv::line(page, {20, 20}, {180, 180}, 0, 7);   // thick diagonal, 45 deg in image coordinates
  cv::line(page, {20, 180}, {120, 180}, 0, 5);  // thick horizontal
  LineArtResult r = line_art_edges(page, {});
  EXPECT_EQ(r.polarity, Polarity::dark_lines) << "a white page with dark lines";
  const cv::Mat& e = r.map.edges;
  // One pixel wide: no 2x2 block fully on.
  for (int y = 0; y + 1 < e.rows; ++y) {
    for (int x = 0; x + 1 < e.cols; ++x) {
      ASSERT_FALSE(e.at<uchar>(y, x) && e.at<uchar>(y + 1, x) && e.at<uchar>(y, x + 1) && e.at<uchar>(y + 1, x + 1))
          << x << "," << y;
    }
  }
  // Each line has about one pixel per unit of its length (minus the thinned ends), not seven.
  const int diagonal = cv::countNonZero(e(cv::Rect(40, 40, 120, 120)));
  EXPECT_GE(diagonal, 110);
  EXPECT_LE(diagonal, 130);
  int along = 0, counted = 0;
  for (int y = 40; y < 160; ++y) {
    for (int x = 40; x < 160; ++x) {
      if (e.at<uchar>(y, x) == 0) continue;
      ++counted;
      along += orientation_error(r.map.orientation.at<float>(y, x), kPi / 4) < 0.05F;
    }
  }
  EXPECT_EQ(along, counted) << "orientation of the diagonal's centre line";
  const cv::Mat bottom = e(cv::Rect(40, 170, 60, 20));
  EXPECT_GE(cv::countNonZero(bottom), 55);
  EXPECT_LE(cv::countNonZero(bottom), 65);
}

TEST(LineArt, EdgeMapsAreBrightOnDarkAndKeptAsTheyAre) {
  cv::Mat map = cv::Mat::zeros(80, 80, CV_8U);
  cv::circle(map, {40, 40}, 25, 90, 1, cv::LINE_8);  // a soft-valued, already thin edge map
  LineArtSettings s;
  s.threshold = 0;
  LineArtResult r = line_art_edges(map, s);
  EXPECT_EQ(r.polarity, Polarity::bright_lines);
  EXPECT_EQ(cv::countNonZero(r.map.edges != (map > 0)), 0) << "thinning keeps a one-pixel curve";
}

TEST(LineArt, InkIsStrictlyBeyondTheThreshold) {
  cv::Mat page(1, 3, CV_8U);
  page.at<uchar>(0, 0) = 127, page.at<uchar>(0, 1) = 128, page.at<uchar>(0, 2) = 129;
  LineArtSettings s;
  s.thin = false;
  s.polarity = Polarity::dark_lines;
  const cv::Mat dark = line_art_edges(page, s).map.edges;
  EXPECT_EQ(dark.at<uchar>(0, 0), 255);
  EXPECT_EQ(cv::countNonZero(dark), 1) << "128 is not darker than 128";
  s.polarity = Polarity::bright_lines;
  const cv::Mat bright = line_art_edges(page, s).map.edges;
  EXPECT_EQ(bright.at<uchar>(0, 2), 255);
  EXPECT_EQ(cv::countNonZero(bright), 1) << "128 is not brighter than 128";
  s.threshold = 0;
  s.polarity = Polarity::dark_lines;
  EXPECT_EQ(cv::countNonZero(line_art_edges(page, s).map.edges), 0) << "nothing is darker than 0";
}

TEST(LineArt, BlankPagesHaveNoLines) {
  EXPECT_EQ(cv::countNonZero(line_art_edges(cv::Mat(60, 60, CV_8U, cv::Scalar(255)), {}).map.edges), 0);
  EXPECT_EQ(cv::countNonZero(line_art_edges(cv::Mat::zeros(60, 60, CV_8U), {}).map.edges), 0);
}

// A valid edge map of `size`: 0/255 edges, orientations in [0, π) on them and 0 elsewhere.
void expect_valid_edge_map(const EdgeMap& map, cv::Size size, const std::string& what) {
  ASSERT_EQ(map.edges.size(), size) << what;
  ASSERT_EQ(map.orientation.size(), size) << what;
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const uchar e = map.edges.at<uchar>(y, x);
      const float a = map.orientation.at<float>(y, x);
      ASSERT_TRUE(e == 0 || e == 255) << what;
      ASSERT_TRUE(e != 0 ? (a >= 0 && a < kPi) : a == 0) << what << " at " << x << "," << y;
    }
  }
}

TEST(EdgeKernels, TinyImagesGiveValidMaps) {
  for (cv::Size size : {cv::Size(1, 1), cv::Size(2, 2), cv::Size(1, 40), cv::Size(40, 1), cv::Size(3, 3)}) {
    cv::Mat image(size, CV_8U);
    cv::randu(image, 0, 256);
    CannySettings s;
    s.median_ksize = 5;
    const std::string what = std::to_string(size.width) + "x" + std::to_string(size.height);
    expect_valid_edge_map(canny_edges(image, s).map, size, "canny " + what);
    expect_valid_edge_map(line_art_edges(image, {}).map, size, "line art " + what);
    EXPECT_EQ(cv::countNonZero(canny_edges(cv::Mat(size, CV_8U, cv::Scalar(90)), s).map.edges), 0)
        << "uniform " << what;
  }
}

TEST(EdgeKernels, InputsAreNeverWrittenTo) {
  // Stages share their inputs: the source's pixels feed every stage that reads them.
  cv::Mat gray = to_gray8(rectangle_photo());
  cv::randn(gray, 128, 40);
  const cv::Mat before = gray.clone();
  CannySettings s;
  s.median_ksize = 5;
  canny_edges(gray, s);
  s.sigma = 0;
  canny_edges(gray, s);
  line_art_edges(gray, {});
  EXPECT_EQ(cv::norm(gray, before, cv::NORM_INF), 0);
  EXPECT_EQ(to_gray8(gray).data, gray.data)
      << "8-bit grey passes through without a copy, so the kernels must not write it";
}

}  // namespace
}  // namespace vp::edges
