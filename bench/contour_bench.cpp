// Vision kernel benchmarks, each against a baseline measured in the same run:
//   raycast — contour.RayCast's sweep against the naive ray walk (the oracle of the tests), on a
//             400x400 and a 600x450 edge map with k = 8, 16, 32 rays (target: sweep <= 0.3 ms
//             for 400x400, k = 16, one core);
//   edges   — the whole edges.Canny kernel (gray, Gaussian, median, Sobel, Canny, orientations)
//             and edges.FromLineArt against bare cv::Canny on the same image, and the sparse
//             Zhang-Suen thinning against cv::ximgproc::thinning (same output, tested).
// Real inputs from VP_DATA_DIR (default ../shared/data): fdcm_liu/ray.jpg, its shipped edge map
// and an IKEA manual page; synthetic outlines stand in when the data is missing.
// Usage: vp_contour_bench [raycast|edges]...   (default: both). One core unless VP_BENCH_THREADS.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>
#include <random>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "canny.hpp"
#include "gray8.hpp"
#include "line_art.hpp"
#include "ray_cast.hpp"
#include "support/edge_settings.hpp"
#include "thinning.hpp"

namespace {

namespace fs = std::filesystem;
using namespace vp;

using vp::bench::data_dir;
using vp::bench::median_ms;

cv::Mat synthetic_outlines(cv::Size size) {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> x(0, size.width - 1), y(0, size.height - 1), r(10, size.width / 5);
  cv::Mat edges = cv::Mat::zeros(size, CV_8U);
  for (int i = 0; i < 40; ++i)
    cv::ellipse(edges, cv::Point(x(rng), y(rng)), cv::Size(r(rng), r(rng)), i * 17.0, 0, 360, 255);
  return edges;
}

struct EdgeInput {
  std::string name;
  cv::Mat edges;
};

std::vector<EdgeInput> ray_cast_inputs() {
  const fs::path dir = data_dir() / "fdcm_liu";
  const cv::Mat photo = cv::imread((dir / "ray.jpg").string(), cv::IMREAD_COLOR);
  const cv::Mat shipped = cv::imread((dir / "ray_edges.pgm").string(), cv::IMREAD_GRAYSCALE);
  if (photo.empty() || shipped.empty()) {
    std::printf("(real data not found in %s: synthetic outlines instead)\n", dir.c_str());
    return {{"400x400 synthetic", synthetic_outlines({400, 400})},
            {"600x450 synthetic", synthetic_outlines({600, 450})}};
  }
  cv::Mat small;
  cv::resize(photo, small, {400, 400}, 0, 0, cv::INTER_AREA);
  return {{"400x400 Canny of ray.jpg",
           edges::canny_edges(edges::to_gray8(small), test::shipped_canny_settings()).map.edges},
          {"600x450 Canny of ray.jpg",
           edges::canny_edges(edges::to_gray8(photo), test::shipped_canny_settings()).map.edges},
          {"600x450 ray_edges.pgm", shipped}};
}

void bench_ray_cast() {
  std::printf("raycast: outer contour, naive ray walk vs sweep (median ms per image, gaps closed)\n");
  for (const EdgeInput& input : ray_cast_inputs()) {
    std::printf("  %s, %d edge pixels (%.1f%%)\n", input.name.c_str(), cv::countNonZero(input.edges),
                100.0 * cv::countNonZero(input.edges) / static_cast<double>(input.edges.total()));
    for (int rays : {8, 16, 32}) {
      const contour::RayCastSettings s{rays, 0, true};
      const double naive = median_ms([&] { cv::Mat m = contour::outer_contour_naive(input.edges, s); });
      const double fast = median_ms([&] { auto p = contour::outer_contour_points(input.edges, s); });
      std::printf("    k=%-2d naive %8.3f ms   sweep %6.3f ms   => %5.1fx\n", rays, naive, fast, naive / fast);
    }
  }
}

void bench_edges() {
  const cv::Mat photo = cv::imread((data_dir() / "fdcm_liu/ray.jpg").string(), cv::IMREAD_COLOR);
  const cv::Mat page =
      cv::imread((data_dir() / "ikea/Chair/stefan/manual_pages/page_4_96dpi.png").string(), cv::IMREAD_COLOR);
  if (photo.empty() || page.empty()) {
    std::printf("edges: real data not found in %s, skipped\n", data_dir().c_str());
    return;
  }
  std::printf("edges: whole edge kernels vs bare cv::Canny(gray, 50, 150, L2) on the same image (median ms)\n");
  for (const auto& [name, image] : {std::pair{"ray.jpg 600x450", photo}, std::pair{"manual page_4 794x1123", page}}) {
    const cv::Mat gray = edges::to_gray8(image);
    const double bare = median_ms([&] {
      cv::Mat e;
      cv::Canny(gray, e, 50, 150, 3, true);
    });
    const double canny =
        median_ms([&] { auto r = edges::canny_edges(edges::to_gray8(image), test::shipped_canny_settings()); });
    const double lines = median_ms([&] { auto r = edges::line_art_edges(edges::to_gray8(image), {}); });
    std::printf("  %-22s cv::Canny %6.3f ms   edges.Canny %6.3f ms (%4.1fx)   edges.FromLineArt %6.3f ms (%4.1fx)\n",
                name, bare, canny, canny / bare, lines, lines / bare);
  }
  cv::Mat ink;
  cv::threshold(edges::to_gray8(page), ink, 128, 255, cv::THRESH_BINARY_INV);
  const double opencv = median_ms([&] {
    cv::Mat t;
    cv::ximgproc::thinning(ink, t, cv::ximgproc::THINNING_ZHANGSUEN);
  });
  const double sparse = median_ms([&] { cv::Mat t = edges::zhang_suen_thinning(ink); });
  std::printf("  thinning the manual page's ink: cv::ximgproc::thinning %.3f ms   sparse Zhang-Suen %.3f ms => %.1fx\n",
              opencv, sparse, opencv / sparse);
}

}  // namespace

int main(int argc, char** argv) {
  const char* threads = std::getenv("VP_BENCH_THREADS");
  cv::setNumThreads(threads ? std::atoi(threads) : 1);
  std::printf("OpenCV threads: %d\n", cv::getNumThreads());
  std::vector<std::string> which(argv + 1, argv + argc);
  if (which.empty()) which = {"raycast", "edges"};
  for (const std::string& w : which) {
    if (w == "raycast")
      bench_ray_cast();
    else if (w == "edges")
      bench_edges();
    else {
      std::fprintf(stderr, "unknown benchmark '%s' (raycast, edges)\n", w.c_str());
      return 2;
    }
  }
  return 0;
}
