// lines.Fit's kernel: straight lines at every angle, polygons, gaps, coverage and tolerance,
// min_length, degenerate images, bad settings, determinism.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <random>

#include "chains.hpp"
#include "coverage.hpp"
#include "fit_lines.hpp"

namespace vp::lines {
namespace {

double distance_to_segment(cv::Point2d p, const LineSegment& s) {
  const cv::Point2d a(s.a), ab = cv::Point2d(s.b) - a, ap = p - a;
  const double len2 = ab.dot(ab);
  const double t = len2 > 0 ? std::clamp(ap.dot(ab) / len2, 0.0, 1.0) : 0.0;
  return cv::norm(ap - t * ab);
}

// The share of edge pixels whose centre is within `radius` of some segment, computed exactly.
double exact_coverage(const cv::Mat& edges, const std::vector<LineSegment>& segments, double radius) {
  int total = 0, covered = 0;
  for (int y = 0; y < edges.rows; ++y) {
    for (int x = 0; x < edges.cols; ++x) {
      if (edges.at<uchar>(y, x) == 0) continue;
      ++total;
      for (const LineSegment& s : segments) {
        if (distance_to_segment({double(x), double(y)}, s) <= radius) {
          ++covered;
          break;
        }
      }
    }
  }
  return total == 0 ? 1.0 : covered / double(total);
}

// Whether segment s joins p and q, in either order, each end within `slack` px.
bool joins(const LineSegment& s, cv::Point2d p, cv::Point2d q, double slack) {
  const cv::Point2d a(s.a), b(s.b);
  return (cv::norm(a - p) <= slack && cv::norm(b - q) <= slack) ||
         (cv::norm(a - q) <= slack && cv::norm(b - p) <= slack);
}

std::string describe(const std::vector<LineSegment>& segments) {
  std::string out;
  for (const LineSegment& s : segments) {
    char text[96];
    std::snprintf(text, sizeof text, " (%.2f,%.2f)-(%.2f,%.2f)", s.a.x, s.a.y, s.b.x, s.b.y);
    out += text;
  }
  return out;
}

cv::Mat random_lines(cv::Size size, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> x(0, size.width - 1), y(0, size.height - 1);
  cv::Mat edges = cv::Mat::zeros(size, CV_8U);
  for (int i = 0; i < count; ++i) cv::line(edges, {x(rng), y(rng)}, {x(rng), y(rng)}, 255, 1, cv::LINE_8);
  return edges;
}

TEST(Lines, StraightLineAtEveryAngleIsOneSegmentWithItsEnds) {
  for (double length : {6.0, 12.0, 40.0, 150.0}) {
    for (int degrees = 0; degrees <= 180; degrees += 7) {
      const double t = degrees * std::numbers::pi / 180;
      const cv::Point c(100, 100);
      const cv::Point p(c.x + cvRound(-length / 2 * std::cos(t)), c.y + cvRound(-length / 2 * std::sin(t)));
      const cv::Point q(c.x + cvRound(length / 2 * std::cos(t)), c.y + cvRound(length / 2 * std::sin(t)));
      cv::Mat edges = cv::Mat::zeros(201, 201, CV_8U);
      cv::line(edges, p, q, 255, 1, cv::LINE_8);
      const auto segments = fit_lines(edges, {});
      ASSERT_EQ(segments.size(), 1U) << "length " << length << ", " << degrees << " deg:" << describe(segments);
      EXPECT_TRUE(joins(segments[0], p, q, 1.0))
          << "length " << length << ", " << degrees << " deg:" << describe(segments);
    }
  }
}

TEST(Lines, PolygonGivesItsSides) {
  const std::vector<std::vector<cv::Point>> polygons = {
      {{20, 20}, {180, 20}, {180, 120}, {20, 120}},             // rectangle
      {{30, 150}, {100, 20}, {170, 150}},                       // triangle
      {{100, 15}, {180, 75}, {150, 170}, {50, 170}, {20, 75}},  // pentagon
      {{40, 40}, {160, 60}, {140, 160}, {60, 140}}};            // skewed quadrilateral
  for (const auto& poly : polygons) {
    cv::Mat edges = cv::Mat::zeros(200, 200, CV_8U);
    cv::polylines(edges, poly, true, 255, 1, cv::LINE_8);
    const auto segments = fit_lines(edges, {});
    ASSERT_EQ(segments.size(), poly.size()) << describe(segments);
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const cv::Point p = poly[i], q = poly[(i + 1) % poly.size()];
      bool found = false;
      for (const LineSegment& s : segments) found = found || joins(s, p, q, 1.5);
      EXPECT_TRUE(found) << "side " << p << "-" << q << " not among" << describe(segments);
    }
  }
}

// A line with `gap` consecutive pixels erased at about a third of its length.
cv::Mat broken_line(cv::Point p, cv::Point q, int gap) {
  cv::Mat edges = cv::Mat::zeros(120, 120, CV_8U);
  cv::line(edges, p, q, 255, 1, cv::LINE_8);
  cv::LineIterator it(edges, p, q, 8);
  const int start = it.count / 3;
  for (int i = 0; i < it.count; ++i, ++it) {
    if (i >= start && i < start + gap) edges.at<uchar>(it.pos()) = 0;
  }
  return edges;
}

TEST(Lines, GapsUpToMaxGapAreBridgedLargerOnesAreNot) {
  const std::vector<std::pair<cv::Point, cv::Point>> lines = {
      {{10, 60}, {110, 60}}, {{10, 10}, {110, 110}}, {{10, 20}, {110, 75}}, {{60, 5}, {40, 115}}};
  for (double max_gap : {0.0, 1.0, 2.0, 4.0}) {
    FitSettings s;
    s.max_gap = max_gap;
    for (const auto& [p, q] : lines) {
      for (int gap = 1; gap <= static_cast<int>(max_gap) + 2; ++gap) {
        const auto segments = fit_lines(broken_line(p, q, gap), s);
        const std::string what =
            "max_gap " + std::to_string(max_gap) + ", gap " + std::to_string(gap) + ":" + describe(segments);
        if (gap <= max_gap) {
          ASSERT_EQ(segments.size(), 1U) << what;
          EXPECT_TRUE(joins(segments[0], p, q, 1.0)) << what;
        } else {
          ASSERT_EQ(segments.size(), 2U) << what;
        }
      }
    }
  }
}

TEST(Lines, RandomLineDrawingsAreCoveredWithinTheTolerance) {
  for (double tolerance : {0.5, 1.0, 2.0}) {
    for (unsigned seed = 1; seed <= 6; ++seed) {
      const cv::Mat edges = random_lines({240, 200}, 12, seed);
      FitSettings s;
      s.tolerance = tolerance;
      s.min_length = 0;
      const auto segments = fit_lines(edges, s);
      const double exact = exact_coverage(edges, segments, tolerance + 0.5);
      EXPECT_GE(exact, 0.95) << "seed " << seed << ", tolerance " << tolerance;
      // With the default min_length a few pixels near crossings may be left to short pieces.
      s.min_length = 5;
      EXPECT_GE(exact_coverage(edges, fit_lines(edges, s), tolerance + 0.5), 0.95)
          << "seed " << seed << ", tolerance " << tolerance;
      EXPECT_GE(covered_fraction(edges, fit_lines(edges, s), 1.0), 0.95) << "seed " << seed;
    }
  }
}

TEST(Lines, WithNoMinimumLengthEveryEdgePixelIsWithinTheToleranceOfASegment) {
  // Every pixel supports the segment of its piece's group, and that segment is within the
  // tolerance of each of its pixels: exact, whatever the image (noise, curves, blobs).
  unsigned seed = 1;
  for (double tolerance : {0.0, 0.5, 1.0, 1.5, 3.0}) {
    for (double max_gap : {0.0, 2.0, 5.0}) {
      cv::Mat edges = random_lines({90, 70}, 6, seed++);
      cv::ellipse(edges, {45, 35}, {30, 12}, 20, 0, 360, 255);
      cv::circle(edges, {20, 50}, 9, 255, cv::FILLED);
      std::mt19937 rng(seed++);
      std::bernoulli_distribution noise(0.03);
      for (int y = 0; y < edges.rows; ++y) {
        for (int x = 0; x < edges.cols; ++x) {
          if (noise(rng)) edges.at<uchar>(y, x) = 255;
        }
      }
      FitSettings s;
      s.tolerance = tolerance;
      s.max_gap = max_gap;
      s.min_length = 0;
      EXPECT_EQ(exact_coverage(edges, fit_lines(edges, s), tolerance + 1e-3), 1.0)
          << "tolerance " << tolerance << ", max_gap " << max_gap;
    }
  }
}

TEST(Lines, EverySegmentLiesOnItsEdgePixels) {
  // Each segment's rasterisation stays within tolerance + 0.5 of an edge pixel: nothing is invented
  // across empty space (merges bridge only short gaps).
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const cv::Mat edges = random_lines({240, 200}, 12, seed);
    cv::Mat inverted = edges == 0, distance;
    cv::distanceTransform(inverted, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    for (const LineSegment& s : fit_lines(edges, {})) {
      const int steps = static_cast<int>(std::ceil(s.length() * 4)) + 1;
      for (int i = 0; i <= steps; ++i) {
        const cv::Point2f p = s.a + (s.b - s.a) * (static_cast<float>(i) / static_cast<float>(steps));
        const cv::Point pixel(cvRound(p.x), cvRound(p.y));
        ASSERT_LE(distance.at<float>(pixel), 2.0 + 1.5)
            << "seed " << seed << ", point " << p;  // max_gap 2: at most 1.5 px from a pixel at a gap's middle
      }
    }
  }
}

TEST(Lines, ChainsHoldEveryEdgePixelExactlyOnceAndStepToNeighbours) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    cv::Mat edges = random_lines({97, 61}, 10, seed);
    cv::circle(edges, {40, 30}, 17, 255);
    cv::rectangle(edges, cv::Rect(60, 5, 20, 20), 255, cv::FILLED);
    const Chains chains = trace_chains(edges);
    cv::Mat seen = cv::Mat::zeros(edges.size(), CV_32S);
    for (int c = 0; c < chains.size(); ++c) {
      for (int i = chains.starts[c]; i < chains.starts[c + 1]; ++i) {
        const cv::Point p = chains.points[i];
        ASSERT_NE(edges.at<uchar>(p), 0);
        ++seen.at<int>(p);
        if (i > chains.starts[c]) {
          const cv::Point d = p - chains.points[i - 1];
          ASSERT_LE(std::max(std::abs(d.x), std::abs(d.y)), 1) << "chain " << c << " jumps";
        }
      }
    }
    cv::Mat expected;
    cv::Mat((edges != 0) / 255).convertTo(expected, CV_32S);
    EXPECT_EQ(cv::countNonZero(seen != expected), 0) << "every edge pixel once";
  }
}

TEST(Lines, MinLengthIsRespected) {
  cv::Mat edges = random_lines({200, 200}, 20, 7);
  cv::line(edges, {5, 195}, {8, 195}, 255);  // 3 px end to end
  for (double min_length : {0.0, 2.0, 5.0, 20.0, 80.0}) {
    FitSettings s;
    s.min_length = min_length;
    const auto segments = fit_lines(edges, s);
    for (const LineSegment& seg : segments) EXPECT_GE(seg.length(), min_length);
    bool short_one = false;
    for (const LineSegment& seg : segments) short_one = short_one || joins(seg, {5, 195}, {8, 195}, 0.5);
    EXPECT_EQ(short_one, min_length <= 3.0) << "min_length " << min_length;
  }
}

TEST(Lines, LongestFirst) {
  const auto segments = fit_lines(random_lines({200, 200}, 20, 3), {});
  ASSERT_GT(segments.size(), 5U);
  for (std::size_t i = 1; i < segments.size(); ++i) EXPECT_GE(segments[i - 1].length(), segments[i].length());
}

TEST(Lines, DegenerateImages) {
  EXPECT_TRUE(fit_lines(cv::Mat(), {}).empty());
  EXPECT_TRUE(fit_lines(cv::Mat::zeros(50, 40, CV_8U), {}).empty());
  EXPECT_TRUE(fit_lines(cv::Mat::zeros(1, 1, CV_8U), {}).empty());
  EXPECT_TRUE(fit_lines(cv::Mat(1, 1, CV_8U, cv::Scalar(255)), {}).empty()) << "a point is shorter than min_length";
  FitSettings keep_all;
  keep_all.min_length = 0;
  ASSERT_EQ(fit_lines(cv::Mat(1, 1, CV_8U, cv::Scalar(255)), keep_all).size(), 1U);
  // A full row and a full column: segments along the border.
  const auto row = fit_lines(cv::Mat(1, 64, CV_8U, cv::Scalar(255)), {});
  ASSERT_EQ(row.size(), 1U);
  EXPECT_TRUE(joins(row[0], {0, 0}, {63, 0}, 0.01)) << describe(row);
  const auto column = fit_lines(cv::Mat(64, 1, CV_8U, cv::Scalar(255)), {});
  ASSERT_EQ(column.size(), 1U);
  EXPECT_TRUE(joins(column[0], {0, 0}, {0, 63}, 0.01)) << describe(column);
  cv::Mat frame = cv::Mat::zeros(30, 50, CV_8U);
  cv::rectangle(frame, cv::Rect(0, 0, 50, 30), 255);
  const auto sides = fit_lines(frame, {});
  ASSERT_EQ(sides.size(), 4U) << describe(sides);
  for (const auto& [p, q] : {std::pair{cv::Point(0, 0), cv::Point(49, 0)},
                             {cv::Point(49, 0), cv::Point(49, 29)},
                             {cv::Point(49, 29), cv::Point(0, 29)},
                             {cv::Point(0, 29), cv::Point(0, 0)}}) {
    bool found = false;
    for (const LineSegment& s : sides) found = found || joins(s, p, q, 1.0);
    EXPECT_TRUE(found) << p << "-" << q << ":" << describe(sides);
  }
}

TEST(Lines, DenseBlockStaysBounded) {
  for (int side : {2, 3, 17, 300, 1000}) {
    const cv::Mat block(side, side, CV_8U, cv::Scalar(255));
    const auto start = std::chrono::steady_clock::now();
    const auto segments = fit_lines(block, {});
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 10.0) << side;  // linear in the pixels: about 0.07 s for 1000x1000 in a release build
    EXPECT_LE(segments.size(), static_cast<std::size_t>(side) * side);
    const double covered = side <= 300 ? exact_coverage(block, segments, 1.5) : covered_fraction(block, segments, 1.0);
    EXPECT_GE(covered, side >= 17 ? 0.9 : 0.0) << side;
  }
}

TEST(Lines, AnyNonzeroValueIsAnEdge) {
  const cv::Mat edges = random_lines({150, 120}, 10, 11);
  cv::Mat soft = edges.clone();
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> level(1, 255);
  for (int y = 0; y < soft.rows; ++y) {
    for (int x = 0; x < soft.cols; ++x) {
      if (soft.at<uchar>(y, x) != 0) soft.at<uchar>(y, x) = static_cast<uchar>(level(rng));
    }
  }
  const auto a = fit_lines(edges, {}), b = fit_lines(soft, {});
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].a == b[i].a && a[i].b == b[i].b);
}

TEST(Lines, BadImagesThrowAndZeroSettingsWork) {
  const cv::Mat edges = random_lines({50, 50}, 3, 1);
  EXPECT_THROW(fit_lines(cv::Mat::zeros(10, 10, CV_16U), {}), std::runtime_error);
  EXPECT_THROW(fit_lines(cv::Mat::zeros(10, 10, CV_8UC3), {}), std::runtime_error);
  FitSettings zero;
  zero.min_length = zero.max_gap = zero.tolerance = 0;
  EXPECT_NO_THROW(fit_lines(edges, zero));
}

TEST(Lines, SameInputSameSegments) {
  cv::Mat edges = random_lines({300, 240}, 30, 9);
  cv::circle(edges, {150, 120}, 60, 255);
  cv::ellipse(edges, {100, 100}, {50, 20}, 30, 0, 360, 255);
  const auto a = fit_lines(edges, {}), b = fit_lines(edges.clone(), {});
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].a == b[i].a && a[i].b == b[i].b) << i;
}

TEST(Lines, CirclesBecomePolygonsWithinTheTolerance) {
  for (int radius : {10, 40, 90}) {
    cv::Mat edges = cv::Mat::zeros(200, 200, CV_8U);
    cv::circle(edges, {100, 100}, radius, 255, 1, cv::LINE_8);
    FitSettings s;
    s.min_length = 0;
    const auto segments = fit_lines(edges, s);
    EXPECT_GE(exact_coverage(edges, segments, 1.5), 0.99) << radius;
    // A chord at sagitta 1 spans about 2·sqrt(2r): the polygon needs about π·sqrt(r/2) sides, not one per pixel.
    EXPECT_LE(segments.size(), static_cast<std::size_t>(3 * std::numbers::pi * std::sqrt(radius / 2.0) + 4)) << radius;
  }
}

}  // namespace
}  // namespace vp::lines
