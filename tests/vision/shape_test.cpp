// The shape plugin's kernels: principal axis, turning and scaling into a template's frame.
#include <gtest/gtest.h>

#include <numbers>
#include <opencv2/imgproc.hpp>
#include <vp/error.hpp>

#include "normalize.hpp"
#include "principal_axis.hpp"

namespace vp::shape {
namespace {

constexpr double kPi = std::numbers::pi;

double angle_error(double a, double b) {  // directions, modulo 2π
  double d = std::fmod(std::abs(a - b), 2 * kPi);
  return std::min(d, 2 * kPi - d);
}

// An arrow-like outline: a long bar with a wide head at one end, pointing along `angle`. Its
// third moment says which end is the head.
Contour arrow(double angle, cv::Size size = {300, 300}, double length = 160) {
  const cv::Point2d c(size.width / 2.0, size.height / 2.0), d(std::cos(angle), std::sin(angle)), n(-d.y, d.x);
  const double half = length / 2;
  std::vector<cv::Point> outline;
  for (cv::Point2d p : {c - half * d + 8 * n, c + (half - 40) * d + 8 * n, c + (half - 40) * d + 30 * n, c + half * d,
                        c + (half - 40) * d - 30 * n, c + (half - 40) * d - 8 * n, c - half * d - 8 * n}) {
    outline.emplace_back(cvRound(p.x), cvRound(p.y));
  }
  cv::Mat mask = cv::Mat::zeros(size, CV_8U);
  cv::polylines(mask, outline, true, 255, 1, cv::LINE_8);
  Contour contour;
  contour.size = size;
  cv::findNonZero(mask, contour.points);
  contour.orientations.assign(contour.points.size(), 0.0F);
  return contour;
}

int components(const Contour& c) {
  cv::Mat mask = cv::Mat::zeros(c.size, CV_8U), labels;
  for (const cv::Point& p : c.points) mask.at<uchar>(p) = 255;
  return cv::connectedComponents(mask, labels, 8) - 1;
}

TEST(PrincipalAxis, FollowsTheShapeAllTheWayRound) {
  for (int degrees = 0; degrees < 360; degrees += 15) {
    const double angle = degrees * kPi / 180;
    const PrincipalAxis axis = fit_principal_axis(arrow(angle).points);
    EXPECT_LT(angle_error(axis.angle, angle + kPi), 2.0 * kPi / 180)
        << degrees << " deg: the long tail is the bar, away from the head";
    EXPECT_NEAR(axis.centre.x, 150, 30);
    EXPECT_GT(axis.elongation, 1.5);
    EXPECT_FALSE(axis.ambiguous);
  }
}

TEST(PrincipalAxis, CircleIsAmbiguousAndTooFewPointsThrow) {
  cv::Mat mask = cv::Mat::zeros(100, 100, CV_8U);
  cv::circle(mask, {50, 50}, 30, 255);
  std::vector<cv::Point> points;
  cv::findNonZero(mask, points);
  EXPECT_TRUE(fit_principal_axis(points).ambiguous);
  EXPECT_THROW(fit_principal_axis({}), Error);
  EXPECT_THROW(fit_principal_axis({cv::Point(3, 4)}), Error);
}

TEST(Normalize, FitsTheTargetSizeWithoutCuttingAndKeepsTheAspect) {
  for (int size : {150, 400}) {
    const Contour input = arrow(0.3, {600, 450}, 300);
    const Normalized n = normalize_contour(input, {300, 225}, -0.3, {size, 4});
    const cv::Rect box = cv::boundingRect(n.contour.points);
    EXPECT_EQ(std::max(n.contour.size.width, n.contour.size.height), size);
    EXPECT_EQ(box.x, 4) << "the margin on the left";
    EXPECT_EQ(box.y, 4);
    EXPECT_EQ(box.x + box.width, n.contour.size.width - 4) << "and on the right: nothing cut, nothing wasted";
    // Turned back to the x axis, the arrow is its length long and 60 wide.
    EXPECT_NEAR(static_cast<double>(box.height) / box.width, 60.0 / 300.0, 0.02);
    EXPECT_NEAR(n.scale, (size - 9) / 300.0, 0.02 * n.scale);
    EXPECT_EQ(components(n.contour), 1) << "scaling up keeps a closed outline closed";
    // Every input point lands where the reported transform says, on the output contour.
    cv::Mat drawn = cv::Mat::zeros(n.contour.size, CV_8U);
    for (const cv::Point& q : n.contour.points) drawn.at<uchar>(q) = 255;
    cv::Mat distance;
    cv::distanceTransform(drawn == 0, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    const double c = std::cos(n.rotation), sn = std::sin(n.rotation);
    for (const cv::Point& p : input.points) {
      const cv::Point2d d = cv::Point2d(p) - n.centre;
      const cv::Point2d q = n.scale * cv::Point2d(c * d.x - sn * d.y, sn * d.x + c * d.y) + n.origin;
      ASSERT_LE(distance.at<float>(cvRound(q.y), cvRound(q.x)), 1.0F) << "input " << p << " maps to " << q;
    }
  }
}

TEST(Normalize, TurningByKnownAnglesGivesTheSameShape) {
  const Contour upright = arrow(0);
  const Contour reference = normalize_contour(upright, fit_principal_axis(upright.points).centre, 0, {150, 4}).contour;
  for (int degrees : {30, 90, 135, 200, 290}) {
    const Contour turned = arrow(degrees * kPi / 180);
    const PrincipalAxis axis = fit_principal_axis(turned.points);
    const Normalized n = normalize_contour(turned, axis.centre, -degrees * kPi / 180, {150, 4});
    EXPECT_LT(chamfer_cost(n.contour, reference), 1.0) << degrees << " deg turned back";
    const Normalized wrong = normalize_contour(turned, axis.centre, -degrees * kPi / 180 + kPi, {150, 4});
    EXPECT_GT(chamfer_cost(wrong.contour, reference), 3.0) << degrees << " deg turned the wrong half-turn";
  }
}

TEST(Normalize, TheTemplateSettlesTheSenseWhenTheAxisHasItWrong) {
  const Contour drawing = arrow(0);
  for (int degrees : {40, 160, 250}) {
    const Contour photo = arrow(degrees * kPi / 180);
    const PrincipalAxis axis = fit_principal_axis(photo.points), reference = fit_principal_axis(drawing.points);
    for (bool wrong : {false, true}) {
      // An axis whose sense is wrong (as a third moment near zero can make it) must still end on the drawing.
      const double angle = axis.angle + (wrong ? kPi : 0);
      const TemplateFit fit = normalize_to_template(photo, axis.centre, angle, drawing, reference.angle, {150, 4});
      EXPECT_EQ(fit.half_turn, wrong) << degrees << " deg";
      const double turned = fit.normalized.rotation;
      EXPECT_LT(std::abs(std::remainder(turned + degrees * kPi / 180, 2 * kPi)), 2 * kPi / 180)
          << degrees << " deg, wrong sense " << wrong;
      EXPECT_LT(std::min(fit.cost_theta, fit.cost_theta_pi), 1.0);
      EXPECT_GT(std::max(fit.cost_theta, fit.cost_theta_pi), 3.0);
    }
  }
}

TEST(Normalize, OrientationsTurnWithThePoints) {
  Contour bar;
  bar.size = {100, 100};
  for (int x = 20; x < 80; ++x) bar.points.emplace_back(x, 50), bar.orientations.push_back(0.0F);
  const Normalized n = normalize_contour(bar, {50, 50}, kPi / 2, {100, 2});
  ASSERT_FALSE(n.contour.points.empty());
  for (float a : n.contour.orientations) EXPECT_NEAR(a, kPi / 2, 1e-5);
}

TEST(Normalize, RejectsEmptyAndMalformedContours) {
  EXPECT_THROW(normalize_contour(Contour{}, {0, 0}, 0, {}), Error);
  Contour outside = arrow(0);
  outside.points.emplace_back(1000, 1000);
  outside.orientations.push_back(0);
  EXPECT_THROW(normalize_contour(outside, {150, 150}, 0, {}), Error);
  Contour mismatched = arrow(0);
  mismatched.orientations.pop_back();
  EXPECT_THROW(normalize_contour(mismatched, {150, 150}, 0, {}), Error);
}

TEST(Normalize, NeverExceedsTheTargetSize) {
  // Rounding once made ceil(extent * size / extent) one more than the size.
  cv::RNG rng(11);
  for (int i = 0; i < 500; ++i) {
    Contour c;
    c.size = {300, 300};
    cv::Mat mask = cv::Mat::zeros(c.size, CV_8U);
    cv::line(mask, {rng.uniform(0, 300), rng.uniform(0, 300)}, {rng.uniform(0, 300), rng.uniform(0, 300)}, 255);
    cv::findNonZero(mask, c.points);
    c.orientations.assign(c.points.size(), 0.0F);
    const int size = rng.uniform(8, 500), margin = rng.uniform(0, size / 2 - 1);
    const Normalized n = normalize_contour(c, {150, 150}, rng.uniform(-4.0, 4.0), {size, margin});
    ASSERT_LE(n.contour.size.width, size) << "case " << i;
    ASSERT_LE(n.contour.size.height, size) << "case " << i;
    ASSERT_TRUE(c.points.size() < 2 || std::max(n.contour.size.width, n.contour.size.height) >= size - 1)
        << "case " << i;
    ASSERT_EQ(contour_problem(n.contour), "") << "case " << i;
  }
}

TEST(Normalize, DegenerateContoursStillGiveAResult) {
  Contour line;
  line.size = {50, 50};
  for (int x = 10; x < 40; ++x) line.points.emplace_back(x, 20), line.orientations.push_back(0.0F);
  const Normalized flat = normalize_contour(line, fit_principal_axis(line.points).centre, 0, {150, 4});
  EXPECT_EQ(flat.contour.size, cv::Size(150, 9)) << "a straight line is the longer side and a margin either way";
  EXPECT_EQ(flat.contour.points.size(), 150U - 8);

  Contour twice;
  twice.size = {10, 10};
  twice.points = {{3, 3}, {3, 3}};
  twice.orientations = {0.0F, 0.0F};
  const PrincipalAxis axis = fit_principal_axis(twice.points);
  EXPECT_TRUE(axis.ambiguous) << "one point twice has no axis";
  const Normalized dot = normalize_contour(twice, axis.centre, 0, {150, 4});
  EXPECT_EQ(dot.contour.points.size(), 1U);
  EXPECT_DOUBLE_EQ(dot.scale, 1.0);
}

}  // namespace
}  // namespace vp::shape
