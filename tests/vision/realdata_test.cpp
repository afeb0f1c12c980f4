// The vision kernels on real data from ../shared/data (label realdata): Canny against the FDCM
// demo's edge maps, ray casting on real edge maps and on the IKEA manual's line art, whose outer
// contours must lie on the hand-made part masks' boundaries. Each floor is below the figure
// measured when it was set (in the comment), so a regression fails and noise does not.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "canny.hpp"
#include "gray8.hpp"
#include "line_art.hpp"
#include "ray_cast.hpp"
#include "support/edge_settings.hpp"
#include "support/real_data.hpp"

namespace vp::test {
namespace {

namespace fs = std::filesystem;

cv::Mat read(const fs::path& path, int flags) {
  cv::Mat image = cv::imread(path.string(), flags);
  if (image.empty()) ADD_FAILURE() << "cannot read " << path;
  return image;
}

// Fraction of the non-zero pixels of `a` that have a non-zero pixel of `b` within `radius`.
double fraction_near(const cv::Mat& a, const cv::Mat& b, double radius) {
  cv::Mat distance;
  cv::distanceTransform(b == 0, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  std::vector<cv::Point> points;
  cv::findNonZero(a, points);
  if (points.empty()) return 0;
  std::size_t near = 0;
  for (const cv::Point& p : points) near += distance.at<float>(p) <= radius;
  return static_cast<double>(near) / static_cast<double>(points.size());
}

TEST(RealData, CannyEdgesOverlapTheShippedEdgeMaps) {
  REQUIRE_DATA("fdcm_liu/ray.jpg");
  for (const char* name : {"ray", "four", "pale", "ceazanne"}) {
    const fs::path dir = data_dir() / "fdcm_liu";
    const cv::Mat photo = read(dir / (std::string(name) + ".jpg"), cv::IMREAD_COLOR);
    const cv::Mat shipped = read(dir / (std::string(name) + "_edges.pgm"), cv::IMREAD_GRAYSCALE);
    ASSERT_EQ(photo.size(), shipped.size()) << name;
    const cv::Mat ours = edges::canny_edges(edges::to_gray8(photo), shipped_canny_settings()).map.edges;
    // The shipped maps are soft (Berkeley Pb): their strong edges are the ones to find.
    const cv::Mat strong = shipped >= 64;
    const double recall = fraction_near(strong, ours, 2.0), precision = fraction_near(ours, shipped > 0, 2.0);
    std::printf(
        "%-9s strong Pb edges with a Canny edge within 2 px: %.3f; Canny edges within 2 px of a Pb edge: %.3f\n", name,
        recall, precision);
    // Measured 2026-12-13: recall ray 0.74, four 0.96, pale 0.94, ceazanne 0.75; precision 0.61-0.91.
    EXPECT_GE(recall, 0.65) << name;
    EXPECT_GE(precision, 0.55) << name;
  }
}

TEST(RealData, RayCastSweepMatchesTheOracleOnRealEdgeMaps) {
  REQUIRE_DATA("fdcm_liu/ray_edges.pgm");
  for (const char* name : {"ray", "four", "pale", "ceazanne"}) {
    const cv::Mat shipped = read(data_dir() / "fdcm_liu" / (std::string(name) + "_edges.pgm"), cv::IMREAD_GRAYSCALE);
    for (int rays : {8, 16, 32}) {
      for (bool gaps : {false, true}) {
        const contour::RayCastSettings s{rays, 0, gaps};
        const cv::Mat fast = contour::outer_contour(shipped, s), naive = contour::outer_contour_naive(shipped, s);
        EXPECT_EQ(cv::countNonZero(fast != naive), 0) << name << ", " << rays << " rays, gaps closed " << gaps;
      }
    }
  }
}

struct PartLabel {
  int step = 0;
  cv::Vec3b bgr;
  std::string page, mask, parts;
  bool group = false;
};

std::vector<PartLabel> ikea_labels() {
  std::ifstream in(data_dir() / "ikea/Chair/stefan/labels.json");
  const nlohmann::json labels = nlohmann::json::parse(in);
  std::vector<PartLabel> out;
  for (const nlohmann::json& l : labels) {
    PartLabel p;
    p.step = l.at("step").get<int>();
    const auto rgb = l.at("colour").get<std::vector<int>>();
    p.bgr = cv::Vec3b(static_cast<uchar>(rgb[2]), static_cast<uchar>(rgb[1]), static_cast<uchar>(rgb[0]));
    p.page = l.at("page").get<std::string>();
    p.mask = l.at("mask").get<std::string>();
    p.group = l.at("group").get<bool>();
    for (const auto& part : l.at("parts")) p.parts += (p.parts.empty() ? "" : "+") + part.get<std::string>();
    out.push_back(p);
  }
  return out;
}

TEST(RealData, ManualPagesReduceToOuterContours) {
  REQUIRE_DATA("ikea/Chair/stefan/manual_pages");
  for (const char* page : {"page_3_96dpi.png", "page_4_96dpi.png", "page_6_96dpi.png"}) {
    const cv::Mat gray = edges::to_gray8(read(data_dir() / "ikea/Chair/stefan/manual_pages" / page, cv::IMREAD_COLOR));
    const edges::LineArtResult lines = edges::line_art_edges(gray, {});
    ASSERT_EQ(lines.polarity, edges::Polarity::dark_lines) << page;
    const contour::RayCastSettings s{16, 0, true};
    const cv::Mat outer = contour::outer_contour(lines.map.edges, s);
    const int all = cv::countNonZero(lines.map.edges), kept = cv::countNonZero(outer);
    std::printf("%s: %d line pixels, %d on outer contours (%.2f)\n", page, all, kept, static_cast<double>(kept) / all);
    EXPECT_EQ(cv::countNonZero(outer & ~lines.map.edges), 0) << "the contour is made of line pixels";
    // Measured: 0.24-0.31 of the line pixels are outer; the drawings' inner lines go.
    EXPECT_LT(kept, all * 6 / 10) << page;
    EXPECT_GT(kept, all / 10) << page;
    EXPECT_EQ(cv::countNonZero(outer != contour::outer_contour_naive(lines.map.edges, s)), 0) << page;
  }
}

TEST(RealData, PartDrawingContoursLieOnTheirMaskBoundaries) {
  REQUIRE_DATA("ikea/Chair/stefan/labels.json");
  const fs::path root = data_dir() / "ikea/Chair/stefan";
  for (const PartLabel& label : ikea_labels()) {
    const cv::Mat page = edges::to_gray8(read(root / label.page, cv::IMREAD_COLOR));
    const cv::Mat masks = read(root / label.mask, cv::IMREAD_COLOR);
    ASSERT_EQ(page.size(), masks.size()) << label.page;
    cv::Mat mask;
    cv::inRange(masks, cv::Scalar(label.bgr), cv::Scalar(label.bgr), mask);
    ASSERT_GT(cv::countNonZero(mask), 1000) << "step " << label.step << " parts " << label.parts;

    // The part's own drawing: the page's ink near its mask, nothing else.
    cv::Mat near_mask, drawing(page.size(), CV_8U, cv::Scalar(255));
    cv::dilate(mask, near_mask, cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7}));
    page.copyTo(drawing, near_mask);
    const cv::Mat lines = edges::line_art_edges(drawing, {}).map.edges;
    const cv::Mat outer = contour::outer_contour(lines, {16, 0, true});

    // The mask's outer boundary: a part's holes (between a backrest's slats) are not outer contour.
    std::vector<std::vector<cv::Point>> outlines;
    cv::findContours(mask.clone(), outlines, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    cv::Mat boundary = cv::Mat::zeros(mask.size(), CV_8U);
    cv::drawContours(boundary, outlines, -1, 255);
    const double on_boundary = fraction_near(outer, boundary, 3.0), covered = fraction_near(boundary, outer, 3.0);
    const double lines_on_boundary = fraction_near(lines, boundary, 3.0);
    std::printf("step %d parts %-12s contour on mask boundary %.3f (all lines %.3f), boundary covered %.3f\n",
                label.step, label.parts.c_str(), on_boundary, lines_on_boundary, covered);
    // Measured 2026-12-13 over the 8 labelled regions: on boundary 0.934-0.999 (all lines 0.34-0.70),
    // outer boundary covered 0.947-1.000.
    EXPECT_GE(on_boundary, 0.90) << "parts " << label.parts;
    EXPECT_GT(on_boundary, lines_on_boundary) << "the contour is closer to the boundary than the drawing's lines are";
    EXPECT_GE(covered, 0.90) << "parts " << label.parts;
  }
}

}  // namespace
}  // namespace vp::test
