// Line-fitting benchmark: lines.Fit's kernel (vp::lines::fit_lines) against OpenCV's Fast Line
// Detector (cv::ximgproc::createFastLineDetector, told the input is already an edge map:
// canny_aperture_size 0, length_threshold = min_length, its default distance threshold 1.414)
// and a plain chain-and-split baseline kept here (cv::findContours + cv::approxPolyDP with
// epsilon = tolerance, polygon sides >= min_length), all on the same edge maps, one core.
//
// Inputs, from VP_DATA_DIR (default ../shared/data): cv::Canny(gray fdcm_liu/ray.jpg, 50, 150)
// with no blur (a dense, textured edge map), and the shipped Pb edge map fdcm_liu/ray_edges.pgm
// thresholded at > 0; random line drawings stand in when the data is missing.
//
// Coverage: the share of the edge pixels whose centre lies within 1 px (Euclidean) of a pixel
// of the fitted segments' rasterisation (cv::line, thickness 1, LINE_8, end points to 1/16 px),
// from a distance transform of that drawing (vp::lines::covered_fraction). Time: median ms of
// one call (FLD's includes cloning the 270 KB input, which it may write into).
// Usage: vp_lines_bench. One core unless VP_BENCH_THREADS.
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
#include "coverage.hpp"
#include "fit_lines.hpp"

namespace {

namespace fs = std::filesystem;
using vp::LineSegment;

using vp::bench::data_dir;
using vp::bench::median_ms;

std::vector<LineSegment> fld(const cv::Mat& edges, int length_threshold, bool merge) {
  static thread_local cv::Ptr<cv::ximgproc::FastLineDetector> detectors[2];
  cv::Ptr<cv::ximgproc::FastLineDetector>& detector = detectors[merge ? 1 : 0];
  if (!detector) detector = cv::ximgproc::createFastLineDetector(length_threshold, 1.414213562F, 50, 50, 0, merge);
  std::vector<cv::Vec4f> found;
  detector->detect(edges.clone(), found);
  std::vector<LineSegment> out;
  out.reserve(found.size());
  for (const cv::Vec4f& l : found) out.push_back({{l[0], l[1]}, {l[2], l[3]}});
  return out;
}

// The baseline: every contour of the edge pixels (each thin line is walked round, both sides)
// simplified by Douglas–Peucker to `tolerance`; the polygon sides at least min_length long.
std::vector<LineSegment> contours_and_dp(const cv::Mat& edges, const vp::lines::FitSettings& s) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(edges, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  std::vector<LineSegment> out;
  std::vector<cv::Point> poly;
  for (const auto& c : contours) {
    cv::approxPolyDP(c, poly, s.tolerance, true);
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const LineSegment seg{cv::Point2f(poly[i]), cv::Point2f(poly[(i + 1) % poly.size()])};
      if (poly.size() > 1 && seg.length() >= s.min_length) out.push_back(seg);
    }
  }
  return out;
}

cv::Mat random_lines(cv::Size size, int count) {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> x(0, size.width - 1), y(0, size.height - 1);
  cv::Mat edges = cv::Mat::zeros(size, CV_8U);
  for (int i = 0; i < count; ++i) cv::line(edges, {x(rng), y(rng)}, {x(rng), y(rng)}, 255, 1, cv::LINE_8);
  return edges;
}

struct Input {
  std::string name;
  cv::Mat edges;
};

std::vector<Input> inputs() {
  const fs::path dir = data_dir() / "fdcm_liu";
  const cv::Mat gray = cv::imread((dir / "ray.jpg").string(), cv::IMREAD_GRAYSCALE);
  const cv::Mat pb = cv::imread((dir / "ray_edges.pgm").string(), cv::IMREAD_GRAYSCALE);
  if (gray.empty() || pb.empty()) {
    std::printf("(real data not found in %s: random line drawings instead)\n", dir.c_str());
    return {{"600x450 random lines", random_lines({600, 450}, 150)}};
  }
  cv::Mat canny, shipped;
  cv::Canny(gray, canny, 50, 150);
  shipped = pb > 0;
  return {{"cv::Canny(ray.jpg, 50, 150), no blur", canny}, {"ray_edges.pgm > 0", shipped}};
}

void row(const char* name, const cv::Mat& edges, const std::function<std::vector<LineSegment>()>& fit,
         double reference_ms) {
  const std::vector<LineSegment> segments = fit();
  const double ms = median_ms([&] { auto r = fit(); });
  double length = 0;
  for (const LineSegment& s : segments) length += s.length();
  std::printf("    %-34s %8.3f ms %6.2fx %7zu %9.0f   %6.1f %%\n", name, ms, reference_ms > 0 ? ms / reference_ms : 1.0,
              segments.size(), length, 100 * vp::lines::covered_fraction(edges, segments, 1.0));
}

}  // namespace

int main() {
  const char* threads = std::getenv("VP_BENCH_THREADS");
  cv::setNumThreads(threads ? std::atoi(threads) : 1);
  std::printf("OpenCV threads: %d\n", cv::getNumThreads());
  std::printf(
      "lines: segments fitted to an edge map (median ms per call; ratio to fit_lines with defaults; coverage = edge "
      "pixels within 1 px of a segment)\n");
  for (const Input& input : inputs()) {
    const int count = cv::countNonZero(input.edges);
    std::printf("  %s: %dx%d, %d edge pixels (%.1f%%)\n", input.name.c_str(), input.edges.cols, input.edges.rows, count,
                100.0 * count / static_cast<double>(input.edges.total()));
    std::printf("    %-34s %11s %7s %7s %9s   %8s\n", "fitter", "time", "ratio", "segments", "length", "coverage");
    const vp::lines::FitSettings defaults;
    const double ours = median_ms([&] { auto r = vp::lines::fit_lines(input.edges, defaults); });
    const int min_length = static_cast<int>(defaults.min_length);
    row(
        "fit_lines (5, 2, 1: defaults)", input.edges, [&] { return vp::lines::fit_lines(input.edges, defaults); },
        ours);
    vp::lines::FitSettings loose = defaults;
    loose.tolerance = 1.414;
    row(
        "fit_lines, tolerance 1.414", input.edges, [&] { return vp::lines::fit_lines(input.edges, loose); }, ours);
    row(
        "FLD, length 5, no merge", input.edges, [&] { return fld(input.edges, min_length, false); }, ours);
    row(
        "FLD, length 5, do_merge", input.edges, [&] { return fld(input.edges, min_length, true); }, ours);
    row(
        "findContours + approxPolyDP(1)", input.edges, [&] { return contours_and_dp(input.edges, defaults); }, ours);
  }
  return 0;
}
