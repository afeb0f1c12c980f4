// vp_detect_bench DRAWINGS_DIR QUERY_SET_DIR [TEMPLATES]
//
// One query set (its views' photos) against the first TEMPLATES (8) drawings of a folder, as
// detect_parts.yaml runs them: the views' edges and contours (Canny, ray casting), their part
// shapes and frames, then detect() in candidate mode and in direct mode — median times of each,
// and the two modes' ratio (the paper's Tables I and II report 15-19 s and 2.2-4.7 s). Make the
// data with examples/detect_parts_demo.sh: vp_detect_bench build/kit/drawings
// build/kit/queries/plank_2_holes_0.
#include <tbb/parallel_for.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <string>
#include <vector>

#include <vp/recycling_pool.hpp>

#include "bench_support.hpp"
#include "canny.hpp"
#include "detector.hpp"
#include "ray_cast.hpp"

namespace fs = std::filesystem;
using namespace vp::detect;

namespace {

std::vector<fs::path> images_in(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".png") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

PartTemplates load_templates(const fs::path& dir, std::size_t count) {
  PartTemplates set;
  for (const fs::path& file : images_in(dir)) {
    if (set.templates.size() == count) break;
    set.templates.push_back(frame_template(file.stem().string(), "",
                                           drawing_shape(cv::imread(file.string(), cv::IMREAD_GRAYSCALE), 128), set));
  }
  return set;
}

// What the pipeline's map computes per view (the views in parallel, as its map runs them): edges
// (colour gradients) and the outer contour.
std::vector<std::pair<vp::EdgeMap, vp::Contour>> view_edges(const std::vector<cv::Mat>& photos) {
  vp::edges::CannySettings canny;
  canny.sigma = 1.0;
  canny.median_ksize = 3;
  canny.low = 30;
  canny.high = 90;
  std::vector<std::pair<vp::EdgeMap, vp::Contour>> out(photos.size());
  tbb::parallel_for(std::size_t{0}, photos.size(), [&](std::size_t i) {
    vp::EdgeMap edges = vp::edges::canny_edges(photos[i], canny).map;
    vp::Contour contour;
    contour.size = edges.edges.size();
    contour.points = vp::contour::outer_contour_points(edges.edges, {});
    for (const cv::Point& p : contour.points) contour.orientations.push_back(edges.orientation.at<float>(p));
    out[i] = {std::move(edges), std::move(contour)};
  });
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: vp_detect_bench DRAWINGS_DIR QUERY_SET_DIR [TEMPLATES]\n");
    return 2;
  }
  vp::keep_freed_memory_for_reuse();  // as vpipe run does
  const std::size_t count = argc > 3 ? static_cast<std::size_t>(std::atoi(argv[3])) : 8;
  const PartTemplates templates = load_templates(argv[1], count);
  std::vector<cv::Mat> photos;
  for (const fs::path& file : images_in(argv[2])) photos.push_back(cv::imread(file.string()));
  const auto edges = view_edges(photos);
  std::vector<QueryView> views;
  // As detect.Parts frames them: each view on its own core, its fields built into the memory of
  // the set before.
  std::vector<FrameStorage> storage(edges.size());
  for (FrameStorage& s : storage) {
    s.coarse = std::make_shared<vp::fdcm::DirectionalCosts>(ShapeFrame::field_settings(templates.coarse));
    s.fine = std::make_shared<vp::fdcm::DirectionalCosts>(ShapeFrame::field_settings(templates.fine));
  }
  auto frame_all = [&] {
    std::vector<std::optional<QueryView>> framed(edges.size());
    views.clear();  // releases the fields for reuse
    tbb::parallel_for(std::size_t{0}, edges.size(), [&](std::size_t i) {
      PartShape shape = part_shape(edges[i].first, edges[i].second);
      add_inner_edges(shape, photos[i]);
      framed[i] = frame_view("view" + std::to_string(i), std::move(shape), templates, storage[i]);
    });
    for (auto& v : framed) views.push_back(std::move(*v));
  };
  const double t_edges = vp::bench::median_ms([&] { view_edges(photos); });
  const double t_frames = vp::bench::median_ms(frame_all);
  DetectSettings candidates, direct;
  direct.direct = true;
  Decision dc, dd;
  const double t_candidates = vp::bench::median_ms([&] { dc = detect(views, templates, candidates); }, 1000);
  const double t_direct = vp::bench::median_ms([&] { dd = detect(views, templates, direct); }, 1000);
  std::printf("%zu views against %zu templates (median ms)\n", views.size(), templates.templates.size());
  std::printf("  edges + contours (Canny, ray casting)   %8.2f\n", t_edges);
  std::printf("  part shapes and frames                  %8.2f\n", t_frames);
  std::printf("  detect, candidates (Table II)           %8.2f   coarse %.2f, fine %.2f   -> %s\n", t_candidates,
              dc.coarse_ms, dc.fine_ms, dc.part.c_str());
  std::printf("  detect, direct (Table I)                %8.2f   -> %s\n", t_direct, dd.part.c_str());
  std::printf("  per query set: candidates %.2f, direct %.2f, ratio direct/candidates %.2f\n",
              t_edges + t_frames + t_candidates, t_edges + t_frames + t_direct,
              (t_edges + t_frames + t_direct) / (t_edges + t_frames + t_candidates));
  return 0;
}
