// The Middlebury dino (real data): the visual hull of its good-silhouette views, with the
// README's silhouette recipe, against the README's tight bounding box.
#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "back_project.hpp"
#include "cameras_file.hpp"
#include "support/real_data.hpp"
#include "visual_hull.hpp"

namespace vp::voxel {
namespace {

double box_iou(const Box& a, const Box& b) {
  double inter = 1, va = 1, vb = 1;
  for (int i = 0; i < 3; ++i) {
    inter *= std::max(0.0, std::min(a.hi[i], b.hi[i]) - std::max(a.lo[i], b.lo[i]));
    va *= a.hi[i] - a.lo[i];
    vb *= b.hi[i] - b.lo[i];
  }
  return inter / (va + vb - inter);
}

TEST(Dino, HullMatchesTheTightBoxAndReprojectsOntoEverySilhouette) {
  REQUIRE_DATA("middlebury/dinoSparseRing/dinoSR_par.txt");
  const auto dir = test::data_dir() / "middlebury/dinoSparseRing";
  const Cameras cameras = io::read_cameras(dir / "dinoSR_par.txt");
  std::ifstream list(dir / "dinoSR_good_silhouette_images.txt");
  std::vector<FeatureView> views;
  for (std::string name; list >> name;) {
    const cv::Mat photo = cv::imread((dir / name).string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(photo.empty()) << name;
    // The README's recipe: threshold at 0.19, dilate by 10 pixels, erode by 7.
    cv::Mat mask = photo > 0.19 * 255;
    cv::dilate(mask, mask, cv::getStructuringElement(cv::MORPH_ELLIPSE, {21, 21}));
    cv::erode(mask, mask, cv::getStructuringElement(cv::MORPH_ELLIPSE, {15, 15}));
    const Camera* camera = cameras.find(std::filesystem::path(name).stem().string());
    ASSERT_NE(camera, nullptr) << name;
    views.push_back({*camera, as_feature(mask)});
  }
  ASSERT_GE(views.size(), 10u);
  const Hull hull = visual_hull(views, HullSettings{});
  const Box tight{{-0.061897, -0.018874, -0.057845}, {0.010897, 0.068227, 0.015495}};
  const double iou = box_iou(hull.bounds, tight);
  double mean = 0;
  for (double r : hull.reprojection_iou) mean += r / static_cast<double>(hull.reprojection_iou.size());
  std::printf(
      "dino: %zu views, %zu voxels of %.2f mm, box IoU %.3f with the tight box, mean reprojection IoU %.3f "
      "(lowest %.3f), box found in %.0f ms, carved in %.0f ms\n",
      views.size(), hull.voxels, 1000 * hull.occupancy.voxel, iou, mean,
      *std::min_element(hull.reprojection_iou.begin(), hull.reprojection_iou.end()), hull.box_ms, hull.carve_ms);
  EXPECT_GE(iou, 0.85);
  EXPECT_GE(mean, 0.93);  // measured: 0.971
}

}  // namespace
}  // namespace vp::voxel
