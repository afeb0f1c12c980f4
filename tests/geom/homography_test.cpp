// Feature homographies recovered from known warps of a textured image, every detector and
// estimator; and the checks that tell a plausible H from a degenerate one.
#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <vp/error.hpp>

#include "feature_homography.hpp"
#include "homography_checks.hpp"

namespace vp::geom {
namespace {

// A deterministic textured scene: random rectangles, circles, lines and text on a gradient.
cv::Mat textured_image(cv::Size size, std::uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat image(size, CV_8U);
  for (int y = 0; y < size.height; ++y) image.row(y).setTo(40 + 120 * y / size.height);
  for (int i = 0; i < 90; ++i) {
    const cv::Point a(rng.uniform(0, size.width), rng.uniform(0, size.height));
    const cv::Point b(rng.uniform(0, size.width), rng.uniform(0, size.height));
    const int grey = rng.uniform(0, 256), kind = rng.uniform(0, 4);
    if (kind == 0) cv::rectangle(image, a, a + cv::Point(rng.uniform(5, 40), rng.uniform(5, 40)), grey, -1);
    if (kind == 1) cv::circle(image, a, rng.uniform(3, 25), grey, rng.uniform(0, 2) ? -1 : 2, cv::LINE_AA);
    if (kind == 2) cv::line(image, a, b, grey, rng.uniform(1, 4), cv::LINE_AA);
    if (kind == 3) cv::putText(image, "vp" + std::to_string(i), a, cv::FONT_HERSHEY_SIMPLEX, 0.8, grey, 2);
  }
  return image;
}

// Largest distance between the image's four corners through the two homographies.
double corner_error(const cv::Matx33d& a, const cv::Matx33d& b, cv::Size size) {
  double worst = 0;
  for (const cv::Point2d c : {cv::Point2d(0, 0), cv::Point2d(size.width, 0), cv::Point2d(size.width, size.height),
                              cv::Point2d(0, size.height)}) {
    const cv::Vec3d p = a * cv::Vec3d(c.x, c.y, 1), q = b * cv::Vec3d(c.x, c.y, 1);
    worst = std::max(worst, std::hypot(p[0] / p[2] - q[0] / q[2], p[1] / p[2] - q[1] / q[2]));
  }
  return worst;
}

struct FeatureCase {
  Features features;
  Estimator estimator;
};

class FeatureHomographyRecovers : public ::testing::TestWithParam<FeatureCase> {};

TEST_P(FeatureHomographyRecovers, KnownWarpsWithinOnePixelAtTheCorners) {
  FeatureSettings s;
  s.features = GetParam().features;
  s.estimator = GetParam().estimator;
  const cv::Mat reference = textured_image({320, 240}, 7);
  // A turn with a scale, a shear with perspective, a shrink with a shift.
  const cv::Matx33d warps[] = {{0.9, -0.25, 60, 0.22, 0.92, 20, 0, 0, 1},
                               {1.05, 0.12, 30, -0.05, 0.95, 40, 0.0004, -0.0003, 1},
                               {0.7, 0.02, 120, -0.03, 0.72, 90, -0.0002, 0.0002, 1}};
  for (const cv::Matx33d& truth : warps) {
    cv::Mat query;
    cv::warpPerspective(reference, query, truth, {480, 400}, cv::INTER_LINEAR, cv::BORDER_CONSTANT, 90);
    const Homography h = feature_homography(detect_features(reference, s), detect_features(query, s), s);
    // Every corner within a pixel, but AKAZE's at the 0.7 shrink: its keypoints, found at other
    // octaves in the two images, sit apart by a fraction of a pixel (1.17 px at the corners).
    const bool akaze_shrink = s.features == Features::akaze && truth(0, 0) < 0.8;
    const double error = corner_error(h.H, truth, reference.size());
    std::printf("%s, warp with scale %.2f: worst corner %.2f px, %d inliers\n", h.method.c_str(), truth(0, 0), error,
                h.inliers);  // the figures docs/stages.md quotes
    EXPECT_LE(error, akaze_shrink ? 1.5 : 1.0) << h.method << ", " << h.inliers << " inliers";
    EXPECT_GE(h.inliers, s.min_inliers);
    EXPECT_LE(h.inliers, h.matches);
    EXPECT_EQ(h.from_size, reference.size());
    EXPECT_EQ(h.to_size, query.size());
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, FeatureHomographyRecovers,
                         ::testing::Values(FeatureCase{Features::akaze, Estimator::magsac},
                                           FeatureCase{Features::akaze, Estimator::ransac},
                                           FeatureCase{Features::orb, Estimator::magsac},
                                           FeatureCase{Features::sift, Estimator::magsac}));

TEST(FeatureHomography, AnUnrelatedImageIsAnErrorNotAGuess) {
  FeatureSettings s;
  const cv::Mat reference = textured_image({320, 240}, 7), other = textured_image({320, 240}, 99);
  try {
    (void)feature_homography(detect_features(reference, s), detect_features(other, s), s);
    FAIL() << "a homography between unrelated images";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("min_inliers"), std::string::npos) << e.what();
  }
}

TEST(FeatureHomography, AFlatImageHasNoFeatures) {
  FeatureSettings s;
  const cv::Mat flat(200, 200, CV_8U, cv::Scalar(128));
  EXPECT_THROW((void)feature_homography(detect_features(textured_image({320, 240}, 7), s), detect_features(flat, s), s),
               Error);
}

const cv::Rect2d kBox(100, 100, 200, 100);

TEST(HomographyChecks, APlausibleViewChangePasses) {
  const cv::Matx33d H(0.95, -0.2, 40, 0.18, 0.9, -10, 0.0003, -0.0002, 1);
  EXPECT_EQ(homography_problem(H, kBox, kBox, {}), "");
  EXPECT_EQ(homography_defect(H, kBox), "");
  EXPECT_EQ(homography_problem(H * -2.0, kBox, kBox, {}), "") << "H and a multiple of it are the same map";
  // Orientation-preserving with a negative top-left entry: x' = (1000 - 0.5 x) / (1 - 0.0015 x)
  // grows with x. Only the determinant, with w > 0 over the box, tells a mirror.
  const cv::Matx33d far(-0.5, 0, 1000, 0, 1, 0, -0.0015, 0, 1);
  const cv::Rect2d near_origin(0, 0, 200, 100);
  EXPECT_EQ(homography_defect(far, near_origin), "");
  HomographyLimits loose;
  loose.max_area_ratio = loose.max_anisotropy = loose.max_distortion = 1e6;
  EXPECT_EQ(homography_problem(far, near_origin, near_origin, loose), "");
}

TEST(HomographyChecks, EachDegenerateCaseIsNamed) {
  struct Case {
    cv::Matx33d H;
    const char* reason;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Case cases[] = {
      {{1, 0, 0, 0, 1, 0, 0, nan, 1}, "not finite"},
      {{1, 0, 0, 0, 1, 0, -0.004, 0, 1}, "horizon"},       // w = 0 at x = 250, inside the box
      {{-1, 0, 500, 0, 1, 0, 0, 0, 1}, "mirrors"},         // a left-right flip
      {{1, 0, 0, 0, 0.2, 100, 0, 0, 1}, "squashes"},       // anisotropy 5
      {{3, 0, -300, 0, 3, -300, 0, 0, 1}, "blows up"},     // area ratio 9
      {{0.3, 0, 100, 0, 0.3, 100, 0, 0, 1}, "collapses"},  // area ratio 11
      {{1, 0, 0, 0, 1, 0, 0.0025, 0, 1}, "stretches"},     // w from 1.25 to 1.75: local scales 2.74 apart
  };
  HomographyLimits limits;
  limits.max_distortion = 2;  // the last case's 2.74 is over it
  for (const Case& c : cases) {
    const std::string problem = homography_problem(c.H, kBox, kBox, limits);
    EXPECT_NE(problem.find(c.reason), std::string::npos) << "expected '" << c.reason << "', got '" << problem << "'";
  }
}

}  // namespace
}  // namespace vp::geom
