// Paper 000's quadrant-corner homography: a warped outline turned back onto its original, the
// point selection's degenerate cases, and the similarity fallback with its reason.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "quadrant_homography.hpp"

namespace vp::geom {
namespace {

// The outline of a filled polygon as a vp.Contour (8-connected border pixels, row-major, their
// orientations from the polygon's edges are not needed here: 0).
Contour outline_of(const std::vector<cv::Point2d>& polygon, cv::Size size) {
  std::vector<cv::Point> vertices;
  for (const cv::Point2d& p : polygon) vertices.emplace_back(cvRound(p.x), cvRound(p.y));
  cv::Mat filled = cv::Mat::zeros(size, CV_8U);
  cv::fillPoly(filled, std::vector<std::vector<cv::Point>>{vertices}, 255);
  cv::Mat inner;
  cv::erode(filled, inner, cv::Mat());
  Contour c;
  c.size = size;
  cv::findNonZero(filled - inner, c.points);
  std::sort(c.points.begin(), c.points.end(),
            [](cv::Point a, cv::Point b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
  c.orientations.assign(c.points.size(), 0.f);
  return c;
}

std::vector<cv::Point2d> through(const cv::Matx33d& H, const std::vector<cv::Point2d>& points) {
  std::vector<cv::Point2d> out;
  for (const cv::Point2d& p : points) {
    const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1);
    out.emplace_back(q[0] / q[2], q[1] / q[2]);
  }
  return out;
}

// A part's outline with four distinct corners, longer than wide (so its axis is well defined).
const std::vector<cv::Point2d> kPart = {{90, 120}, {330, 95}, {350, 230}, {110, 270}};

TEST(QuadrantHomography, AViewChangeIsTurnedBackWithinAPixelAtTheCorners) {
  const cv::Matx33d views[] = {{0.95, 0.08, 15, -0.06, 1.02, 10, 0.0002, -0.0001, 1},
                               {1.1, -0.05, -20, 0.04, 0.9, 30, -0.0003, 0.0002, 1},
                               {0.9, -0.17, 60, 0.17, 0.9, -10, 0, 0, 1}};
  const Contour part = outline_of(kPart, {480, 400});
  for (const cv::Matx33d& view : views) {
    const std::vector<cv::Point2d> seen = through(view, kPart);
    const Homography h = quadrant_homography(outline_of(seen, {480, 400}), part, {});
    ASSERT_EQ(h.method, "quadrant corners") << h.fallback;
    double worst = 0;
    const std::vector<cv::Point2d> back = through(h.H, seen);
    for (std::size_t i = 0; i < kPart.size(); ++i) worst = std::max(worst, cv::norm(back[i] - kPart[i]));
    EXPECT_LE(worst, 1.5) << "corner error through the recovered H";
  }
}

TEST(QuadrantPoints, TheFarthestCornerOfEachQuadrantInTheAxisFrame) {
  // Axis along +x from (0, 0): quadrant 0 is +x +y (down-right on screen).
  const std::vector<cv::Point2f> corners = {{10, 10}, {3, 2}, {-12, 9}, {-8, -11}, {9, -7}, {1, -1}};
  const QuadrantPoints q = quadrant_points(corners, {0, 0}, 0);
  ASSERT_EQ(q.problem, "");
  EXPECT_EQ(q.points[0], cv::Point2f(10, 10));
  EXPECT_EQ(q.points[1], cv::Point2f(-12, 9));
  EXPECT_EQ(q.points[2], cv::Point2f(-8, -11));
  EXPECT_EQ(q.points[3], cv::Point2f(9, -7));
  // The same points with the axis turned a half turn: the quadrants swap in pairs.
  const QuadrantPoints turned = quadrant_points(corners, {0, 0}, CV_PI);
  EXPECT_EQ(turned.points[0], cv::Point2f(-8, -11));
  EXPECT_EQ(turned.points[2], cv::Point2f(10, 10));
}

TEST(QuadrantPoints, DegenerateSelectionsSayWhy) {
  EXPECT_NE(quadrant_points({{10, 10}, {-12, 9}, {-8, -11}}, {0, 0}, 0).problem.find("quadrant 3"), std::string::npos);
  EXPECT_NE(quadrant_points({}, {0, 0}, 0).problem.find("has no corner"), std::string::npos);
  EXPECT_NE(
      quadrant_points({{0.5f, 0.5f}, {-0.5f, 0.5f}, {-0.5f, -0.5f}, {0.5f, -0.5f}}, {0, 0}, 0).problem.find("repeated"),
      std::string::npos);
  // The points of quadrants 0, 1 and 3 on the line y = 2 - x.
  EXPECT_NE(quadrant_points({{1, 1}, {-10, 12}, {-20, -20}, {12, -10}}, {0, 0}, 0).problem.find("collinear"),
            std::string::npos);
}

// A bar two pixels thin has no four usable corners (an empty quadrant, or corners nearly on one
// line): the similarity aligns the two bars instead, and the reason names the query.
TEST(QuadrantHomography, AThinBarFallsBackToTheSimilarityAndSaysWhy) {
  const std::vector<cv::Point2d> bar = {{100, 200}, {340, 200}, {340, 203}, {100, 203}};
  const std::vector<cv::Point2d> half = {{50, 100}, {170, 100}, {170, 101.5}, {50, 101.5}};
  const Homography h = quadrant_homography(outline_of(half, {480, 400}), outline_of(bar, {480, 400}), {});
  EXPECT_EQ(h.method, "similarity");
  EXPECT_EQ(h.fallback.rfind("query: ", 0), 0u) << h.fallback;
  EXPECT_TRUE(h.fallback.find("no corner") != std::string::npos || h.fallback.find("collinear") != std::string::npos)
      << h.fallback;
  const std::vector<cv::Point2d> centre = through(h.H, {{110, 100.75}});
  EXPECT_NEAR(centre[0].x, 220, 1.5);
  EXPECT_NEAR(centre[0].y, 201.5, 1.5);
  EXPECT_NEAR(std::sqrt(cv::determinant(h.H)), 2.0, 0.1) << "the query is scaled to the template's size";
}

}  // namespace
}  // namespace vp::geom
