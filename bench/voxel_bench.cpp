// Back-projection and the visual hull: the sizes (12³ voxels × 6 views × 32 channels,
// 128³ × 16 views × 1 channel) against a baseline in the same run — every voxel centre projected by
// OpenCV's cv::projectPoints and sampled at the nearest pixel, max-pooled — and the Middlebury dino
// end to end (silhouettes, the box found from the rig, 128³ carving, reprojection IoU).
#include <cstdio>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "back_project.hpp"
#include "bench_support.hpp"
#include "cameras_file.hpp"
#include "pool_row.hpp"
#include "visual_hull.hpp"
#include "voxel/synthetic_rig.hpp"

namespace {

using namespace vp;
using namespace vp::voxel;

// The baseline: per view, cv::projectPoints of every voxel centre, then nearest sampling, max pooled.
std::vector<float> projected_by_opencv(const GridSpec& spec, const std::vector<FeatureView>& views) {
  std::vector<cv::Point3d> centres;
  for (int z = 0; z < spec.size[2]; ++z)
    for (int y = 0; y < spec.size[1]; ++y)
      for (int x = 0; x < spec.size[0]; ++x) centres.push_back(spec.origin + spec.voxel * cv::Vec3d(x, y, z));
  const int channels = views.front().feature.channels();
  std::vector<float> pooled(centres.size() * static_cast<std::size_t>(channels), -1e30f);
  std::vector<cv::Point2d> pixels;
  for (const FeatureView& v : views) {
    cv::Vec3d rvec;
    cv::Rodrigues(cv::Mat(v.camera.R), rvec);
    cv::projectPoints(centres, rvec, v.camera.t, v.camera.K, cv::noArray(), pixels);
    for (std::size_t i = 0; i < centres.size(); ++i) {
      const int u = static_cast<int>(std::lround(pixels[i].x)), w = static_cast<int>(std::lround(pixels[i].y));
      if (u < 0 || w < 0 || u >= v.feature.cols || w >= v.feature.rows) continue;
      const float* p = v.feature.ptr<float>(w) + u * channels;
      for (int c = 0; c < channels; ++c) pooled[i * channels + c] = std::max(pooled[i * channels + c], p[c]);
    }
  }
  return pooled;
}

void compare(const char* what, int resolution, int views, int channels) {
  const cv::Size size(640, 480);
  const std::vector<Camera> cams = test::ring(views, 3, 0.8, size, 600);
  cv::RNG rng(3);
  std::vector<FeatureView> fv;
  for (const Camera& c : cams) {
    cv::Mat f(size, CV_32FC(channels));
    rng.fill(f, cv::RNG::UNIFORM, 0, 1);
    fv.push_back({c, f});
  }
  const GridSpec spec = grid_over({{-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}}, resolution);
  const double ours = bench::median_ms([&] { (void)back_project(spec, fv, Pooling::max, Sampling::nearest); });
  const double bilinear = bench::median_ms([&] { (void)back_project(spec, fv, Pooling::max, Sampling::bilinear); });
  const double baseline = bench::median_ms([&] { (void)projected_by_opencv(spec, fv); }, 1000);
  std::printf("%-34s back_project %8.3f ms (bilinear %8.3f ms); cv::projectPoints baseline %9.3f ms: %.1fx\n", what,
              ours, bilinear, baseline, baseline / ours);
  if (channels == 1) {  // the row loop has vector forms for one channel
    for (RowKernel k = widest_row_kernel(); k != RowKernel::portable;) {
      k = static_cast<RowKernel>(static_cast<int>(k) - 1);
      const RowKernel was = limit_row_kernel(k);
      const double narrower = bench::median_ms([&] { (void)back_project(spec, fv, Pooling::max, Sampling::nearest); });
      limit_row_kernel(was);
      std::printf("%-34s %s row loop %8.3f ms: the %s loop %.2fx\n", "", row_kernel_name(k), narrower,
                  row_kernel_name(widest_row_kernel()), narrower / ours);
    }
  }
}

void dino() {
  const auto dir = bench::data_dir() / "middlebury/dinoSparseRing";
  std::ifstream list(dir / "dinoSR_good_silhouette_images.txt");
  if (!list) {
    std::printf("dino: no data at %s (set VP_DATA_DIR)\n", dir.string().c_str());
    return;
  }
  const Cameras cameras = io::read_cameras(dir / "dinoSR_par.txt");
  std::vector<cv::Mat> photos;
  std::vector<const Camera*> cams;
  for (std::string name; list >> name;) {
    photos.push_back(cv::imread((dir / name).string(), cv::IMREAD_GRAYSCALE));
    cams.push_back(cameras.find(std::filesystem::path(name).stem().string()));
  }
  Hull hull;
  const double total = bench::median_ms(
      [&] {
        std::vector<FeatureView> views;
        for (std::size_t i = 0; i < photos.size(); ++i) {
          cv::Mat mask = photos[i] > 0.19 * 255;
          cv::dilate(mask, mask, cv::getStructuringElement(cv::MORPH_ELLIPSE, {21, 21}));
          cv::erode(mask, mask, cv::getStructuringElement(cv::MORPH_ELLIPSE, {15, 15}));
          views.push_back({*cams[i], as_feature(mask)});
        }
        hull = visual_hull(views, HullSettings{});
      },
      2000);
  std::printf(
      "dino (%zu views, 128 voxels across): %.0f ms end to end from decoded photos (box %.0f ms, carving %.0f ms), "
      "%zu voxels\n",
      photos.size(), total, hull.box_ms, hull.carve_ms, hull.voxels);
}

}  // namespace

int main() {
  compare("12^3 voxels x 6 views x 32 channels", 12, 6, 32);
  compare("128^3 voxels x 16 views x 1 channel", 128, 16, 1);
  dino();
}
