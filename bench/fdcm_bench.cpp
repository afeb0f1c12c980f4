// Fast directional chamfer matching benchmarks, each against a plain implementation kept here as
// the baseline and measured in the same run:
//   field    — the directional field of a 600x450 query, 60 channels (target <= 10 ms on 2 cores),
//              against a per-channel cv::distanceTransform build, and against a write floor:
//              filling a buffer of the field's size once (the least any build must do);
//   demo     — the whole ray demo from its edge map: line fitting, field, 1 template over
//              8 scales x 3 aspects (target <= 30 ms; the reference takes 2.35 s), against the
//              plain build plus an exhaustive search without early termination;
//   template — the cost of each extra template over those 24 scale/aspect combinations
//              (target <= 0.5 ms; the reference about 11 ms), against the exhaustive search;
//   memory   — bytes of the field per pixel and channel, with 1 and 16 templates;
//   rebuild  — only the field's rebuild, 40 times: the fastest and the median (no baseline; for
//              profilers: `valgrind --tool=callgrind` counts its instructions, 41 builds).
// Data from VP_DATA_DIR (default ../shared/data): fdcm_liu/ray_edges.pgm and handdrawn_bottle.txt.
// Usage: vp_fdcm_bench [field|demo|template|memory]...   (default: all). Threads: VP_BENCH_THREADS
// (default 2). `vp_fdcm_bench costmap FILE.png` draws docs/fdcm.md's cost map picture instead.
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/parallel_for.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "field.hpp"
#include "fit_lines.hpp"
#include "match.hpp"
#include "row_sums.hpp"
#include "support/fdcm_demo.hpp"
#include "template_files.hpp"

namespace {

namespace fs = std::filesystem;
using namespace vp;
using namespace vp::fdcm;

using vp::bench::data_dir;
using vp::bench::median_ms;

using vp::test::demo_search;
using vp::test::kDemoField;
const lines::FitSettings& kQueryFit = vp::test::kDemoQueryFit;

struct Query {
  cv::Mat edges;  // non-zero = edge
  std::vector<LineSegment> lines;
};

Query load_query() {
  const fs::path file = data_dir() / "fdcm_liu" / "ray_edges.pgm";
  Query q;
  cv::Mat map = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
  if (map.empty()) {
    std::printf("(%s not found: a synthetic 600x450 query instead)\n", file.c_str());
    map = cv::Mat::zeros(450, 600, CV_8U);
    for (int i = 0; i < 60; ++i)
      cv::ellipse(map, {(i * 97) % 600, (i * 61) % 450}, {20 + i % 50, 10 + i % 70}, i * 13.0, 0, 360, 255);
  }
  q.edges = map > 0;
  q.lines = lines::fit_lines(q.edges, kQueryFit);
  return q;
}

TemplateSet load_bottle() {
  const fs::path file = data_dir() / "fdcm_liu" / "handdrawn_bottle.txt";
  TemplateSet set;
  LineTemplate t;
  t.name = "bottle";
  t.file = file.string();
  if (fs::exists(file)) {
    t.lines = read_segment_file(file);
  } else {
    t.lines.size = {71, 181};
    t.lines.segments = {{{2, 2}, {68, 2}}, {{68, 2}, {68, 178}}, {{68, 178}, {2, 178}}, {{2, 178}, {2, 2}}};
  }
  set.templates.push_back(t);
  return set;
}

// --- the plain baseline: one cv::distanceTransform per channel, float volume, per-pixel
// min-plus, float prefix sums along the same digital lines, exhaustive search.
struct PlainField {
  cv::Size size;
  int q;
  std::vector<cv::Mat> prefix;  // per channel, (h + 1) x (w + 2) with the zero border of DirectionalField
};

PlainField plain_field(const ChannelPixels& pixels, cv::Size size, const FieldSettings& s) {
  const int q = s.channels;
  std::vector<cv::Mat> dt(static_cast<std::size_t>(q));
  for (int c = 0; c < q; ++c) {
    cv::Mat free_pixels(size, CV_8U, cv::Scalar(255));
    for (const cv::Point& p : pixels.pixels[static_cast<std::size_t>(c)]) free_pixels.at<uchar>(p) = 0;
    cv::distanceTransform(free_pixels, dt[static_cast<std::size_t>(c)], cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
    cv::min(dt[static_cast<std::size_t>(c)], s.truncation, dt[static_cast<std::size_t>(c)]);
  }
  const auto lambda = static_cast<float>(s.direction_cost);
  std::vector<float> v(static_cast<std::size_t>(q));
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      for (int c = 0; c < q; ++c) v[static_cast<std::size_t>(c)] = dt[static_cast<std::size_t>(c)].at<float>(y, x);
      for (int round = 0; round < 2; ++round) {
        for (int c = 0; c < q; ++c)
          v[static_cast<std::size_t>(c)] =
              std::min(v[static_cast<std::size_t>(c)], v[static_cast<std::size_t>((c + q - 1) % q)] + lambda);
        for (int c = q - 1; c >= 0; --c)
          v[static_cast<std::size_t>(c)] =
              std::min(v[static_cast<std::size_t>(c)], v[static_cast<std::size_t>((c + 1) % q)] + lambda);
      }
      for (int c = 0; c < q; ++c) dt[static_cast<std::size_t>(c)].at<float>(y, x) = v[static_cast<std::size_t>(c)];
    }
  }
  PlainField out{size, q, {}};
  const Channels channels(q, size);
  for (int c = 0; c < q; ++c) {
    cv::Mat p = cv::Mat::zeros(size.height + 1, size.width + 2, CV_32F);
    const ChannelLines& lines = channels.lines(c);
    for (int y = 0; y < size.height; ++y) {
      auto visit = [&](int x) {
        const cv::Point prev = lines.previous({x, y}, size.width);
        p.at<float>(y + 1, x + 1) =
            dt[static_cast<std::size_t>(c)].at<float>(y, x) + p.at<float>(prev.y + 1, prev.x + 1);
      };
      if (lines.x_major && lines.sign < 0) {
        for (int x = size.width - 1; x >= 0; --x) visit(x);
      } else {
        for (int x = 0; x < size.width; ++x) visit(x);
      }
    }
    out.prefix.push_back(p);
  }
  return out;
}

// Exhaustive search over the same variants and grid, no early termination: the best cost.
double plain_search(const PlainField& f, const std::vector<TemplateVariant>& variants, const Channels& channels,
                    const SearchSettings& s, double truncation) {
  double best = std::numeric_limits<double>::infinity();
  for (const TemplateVariant& v : variants) {
    for (int y = -v.reach.y; y + v.reach.y + v.reach.height <= f.size.height; y += s.step) {
      for (int x = -v.reach.x; x + v.reach.x + v.reach.width <= f.size.width; x += s.step) {
        double sum = 0;
        for (const PlacedSegment& seg : v.segments) {
          const ChannelLines& lines = channels.lines(seg.channel);
          const cv::Point start = seg.start + cv::Point(x, y);
          const cv::Point end = lines.advance(start, seg.steps, f.size.width),
                          before = lines.previous(start, f.size.width);
          const cv::Mat& p = f.prefix[static_cast<std::size_t>(seg.channel)];
          sum += p.at<float>(end.y + 1, end.x + 1) - p.at<float>(before.y + 1, before.x + 1);
        }
        best = std::min(best, sum / (truncation * v.pixels));
      }
    }
  }
  return best;
}

void bench_field(const Query& q) {
  const Channels channels(kDemoField.channels, q.edges.size());
  const ChannelPixels pixels = rasterize(q.lines, q.edges.size(), channels);
  std::size_t edge_pixels = 0;
  for (const auto& list : pixels.pixels) edge_pixels += list.size();
  auto cold_start = std::chrono::steady_clock::now();
  DirectionalField field(pixels, q.edges.size(), kDemoField);
  const double cold = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - cold_start).count();
  const double ours = median_ms([&] { field.rebuild(pixels, q.edges.size()); });
  const std::size_t bytes = field.bytes();
  std::vector<Prefix> buffer(bytes / sizeof(Prefix));
  const double floor = median_ms([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, buffer.size(), 1 << 16),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        std::fill(buffer.begin() + static_cast<std::ptrdiff_t>(r.begin()),
                                  buffer.begin() + static_cast<std::ptrdiff_t>(r.end()), Prefix{7});
                      });
  });
  const double plain = median_ms([&] { PlainField f = plain_field(pixels, q.edges.size(), kDemoField); }, 1500);
  std::printf("field %dx%d, %d channels, %zu query segments, %zu channel pixels, %.1f MB:\n", q.edges.cols,
              q.edges.rows, kDemoField.channels, q.lines.size(), edge_pixels, bytes / 1e6);
  std::printf(
      "  ours %.2f ms (first build into fresh memory %.1f ms) | write floor %.2f ms (ours = %.1fx floor) | plain "
      "cv::distanceTransform build %.1f ms (%.0fx ours)\n",
      ours, cold, floor, ours / floor, plain, plain / ours);
}

void bench_rebuild(const Query& q) {
  const ChannelPixels pixels = rasterize(q.lines, q.edges.size(), Channels(kDemoField.channels, q.edges.size()));
  DirectionalField field(pixels, q.edges.size(), kDemoField);
  std::vector<double> ms;
  for (int i = 0; i < 40; ++i) {
    const auto start = std::chrono::steady_clock::now();
    field.rebuild(pixels, q.edges.size());
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  std::printf("field rebuild x40: fastest %.2f ms, median %.2f ms\n", ms.front(), ms[ms.size() / 2]);
}

void print_detections(const char* label, const Detections& found) {
  std::printf("  %s: %zu detections", label, found.detections.size());
  for (std::size_t i = 0; i < std::min<std::size_t>(found.detections.size(), 4); ++i) {
    const Detection& d = found.detections[i];
    std::printf("%s (%d,%d,%d,%d) cost %.4f s %.3f a %.3f", i ? ";" : " —", d.box.x, d.box.y, d.box.width, d.box.height,
                d.cost, d.scale, d.aspect);
  }
  std::printf("\n");
}

void bench_demo(const Query& q) {
  const TemplateSet bottle = load_bottle();
  const SearchSettings s = demo_search();
  Detections found;
  SearchStats stats;
  auto reused = std::make_shared<DirectionalField>(ChannelPixels{std::vector<std::vector<cv::Point>>(60)},
                                                   q.edges.size(), kDemoField);
  SearchScratch scratch;
  // What fdcm_demo does per query once its field memory exists: fit lines, then fdcm.Field prepares
  // the native field and fdcm.Match builds it beside the scaled ones.
  const double whole = median_ms([&] {
    const QueryEdges edges = QueryEdges::from_lines(lines::fit_lines(q.edges, kQueryFit), q.edges.size());
    const LazyField native(reused, edges.at_scale(1.0, reused->channels()), q.edges.size());
    found = search(native, edges, bottle, make_variants(bottle, s, native.channels(), native.max_line_pixels()), s,
                   scratch, &stats);
  });
  const double fit = median_ms([&] { (void)lines::fit_lines(q.edges, kQueryFit); });
  const Channels channels(kDemoField.channels, q.edges.size());
  const ChannelPixels pixels = rasterize(q.lines, q.edges.size(), channels);
  const DirectionalField field(pixels, q.edges.size(), kDemoField);
  const QueryEdges edges = QueryEdges::from_lines(q.lines, q.edges.size());
  const std::vector<TemplateVariant> variants = make_variants(bottle, s, field);
  const double match = median_ms([&] { (void)search(field, edges, bottle, variants, s, scratch); });
  const auto start = std::chrono::steady_clock::now();
  double plain_best = std::numeric_limits<double>::infinity();
  for (double sigma : query_scales(s)) {
    const cv::Size size = edges.scaled_size(sigma);
    const Channels scaled(kDemoField.channels, size);
    const PlainField plain = plain_field(edges.at_scale(sigma, scaled), size, kDemoField);
    plain_best = std::min(plain_best, plain_search(plain, variants, scaled, s, kDemoField.truncation));
  }
  const double plain_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::size_t all_placements = 0;
  for (double sigma : query_scales(s)) {
    const cv::Size size = edges.scaled_size(sigma);
    for (const TemplateVariant& v : variants) {
      const int w = size.width - v.reach.width + 1, h = size.height - v.reach.height + 1;
      if (w > 0 && h > 0)
        all_placements +=
            static_cast<std::size_t>((w + s.step - 1) / s.step) * static_cast<std::size_t>((h + s.step - 1) / s.step);
    }
  }
  std::printf(
      "ray demo (1 template, 8 scales x %zu aspect variants, %zu placements evaluated of %zu (%.1fx fewer), %zu under "
      "the threshold):\n",
      variants.size(), stats.placements, all_placements,
      static_cast<double>(all_placements) / std::max<std::size_t>(stats.placements, 1), stats.candidates);
  std::printf(
      "  whole %.2f ms (fit %.2f, fields of 7 scaled queries + search %.2f) | plain builds + exhaustive search %.0f ms "
      "(%.0fx ours) | reference 2350 ms (%.0fx ours)\n",
      whole, fit, match, plain_ms, plain_ms / whole, 2350.0 / whole);
  std::printf("  best cost ours %.5f, plain %.5f\n", found.detections.empty() ? -1.0 : found.detections.front().cost,
              plain_best);
  print_detections("ours", found);
}

void bench_templates(const Query& q) {
  constexpr int kMany = 32;
  const TemplateSet bottle = load_bottle();
  const SearchSettings s = demo_search();
  const Channels channels(kDemoField.channels, q.edges.size());
  const ChannelPixels pixels = rasterize(q.lines, q.edges.size(), channels);
  const DirectionalField field(pixels, q.edges.size(), kDemoField);
  // 32 distinct templates: the bottle turned by 0, 3, 6, ... degrees.
  TemplateSet many;
  for (int i = 0; i < kMany; ++i) {
    LineTemplate t = bottle.templates.front();
    const cv::Point2f centre(t.lines.size.width / 2.0F, t.lines.size.height / 2.0F);
    const cv::Matx23f turn = cv::getRotationMatrix2D(centre, 3.0 * i, 1.0);
    for (LineSegment& seg : t.lines.segments) {
      auto move = [&](cv::Point2f p) {
        return cv::Point2f(turn(0, 0) * p.x + turn(0, 1) * p.y + turn(0, 2),
                           turn(1, 0) * p.x + turn(1, 1) * p.y + turn(1, 2));
      };
      seg = {move(seg.a), move(seg.b)};
    }
    t.name = "bottle_" + std::to_string(3 * i);
    many.templates.push_back(t);
  }
  TemplateSet one;
  one.templates.push_back(many.templates.front());
  const QueryEdges edges = QueryEdges::from_lines(q.lines, q.edges.size());
  SearchScratch scratch;
  auto extra_template_ms = [&](double& t1, double& t_many) {
    t1 = median_ms([&] { (void)search(field, edges, one, make_variants(one, s, field), s, scratch); });
    t_many = median_ms([&] { (void)search(field, edges, many, make_variants(many, s, field), s, scratch); }, 1500);
    return (t_many - t1) / (kMany - 1);
  };
  double t1 = 0, t_many = 0;
  // The kernel that runs by default first, then the narrower ones: measured after them in the same
  // process, it came out about 10 % slower than measured alone.
  const RowKernel kernel = row_kernel(s.step);
  const double per_template = extra_template_ms(t1, t_many);
  const double widest_t1 = t1, widest_many = t_many;
  for (RowKernel narrower : {RowKernel::avx2, RowKernel::base, RowKernel::none}) {
    if (narrower >= kernel) continue;
    const RowKernel before = limit_row_kernel(narrower);
    std::printf("extra templates, %s kernel: %.3f ms per extra template\n", to_string(narrower),
                extra_template_ms(t1, t_many));
    limit_row_kernel(before);
  }
  t1 = widest_t1, t_many = widest_many;
  double plain_ms = 0,
         plain_best = 1e9;  // exhaustive search of one template over the 8 scaled fields (builds not counted)
  for (double sigma : query_scales(s)) {
    const cv::Size size = edges.scaled_size(sigma);
    const Channels scaled(kDemoField.channels, size);
    const PlainField plain = plain_field(edges.at_scale(sigma, scaled), size, kDemoField);
    const auto start = std::chrono::steady_clock::now();
    plain_best =
        std::min(plain_best, plain_search(plain, make_variants(one, s, field), scaled, s, kDemoField.truncation));
    plain_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  const char* kernel_name = to_string(kernel);
  std::printf(
      "extra templates (24 scale/aspect variants each, %s kernel): 1 template %.2f ms, %d templates %.2f ms -> %.3f ms "
      "per extra template "
      "| exhaustive search %.0f ms per template (%.0fx; its best cost %.4f) | reference ~11 ms (%.1fx)\n",
      kernel_name, t1, kMany, t_many, per_template, plain_ms, plain_ms / per_template, plain_best, 11.0 / per_template);
}

void bench_memory(const Query& q) {
  const Channels channels(kDemoField.channels, q.edges.size());
  const DirectionalField field(rasterize(q.lines, q.edges.size(), channels), q.edges.size(), kDemoField);
  const double per = static_cast<double>(field.bytes()) / (static_cast<double>(q.edges.total()) * kDemoField.channels);
  std::printf(
      "memory: field %.1f MB = %.2f bytes per pixel per channel (2-byte prefix sums + a 1-pixel zero border); "
      "the same for any number of templates (templates add only their variants' segment lists)\n",
      field.bytes() / 1e6, per);
}

// The picture in docs/fdcm.md: the cost of every placement of the bottle on ray's edge map at the
// best detection's scale and aspect (the template's top-left corner at each pixel, in query
// pixels; dark = cheap, 0 to 0.5; grey: the template does not fit), with the threshold's contour
// in white and the best detection circled.
void write_cost_map(const Query& q, const std::string& out) {
  const TemplateSet bottle = load_bottle();
  SearchSettings s = demo_search();
  const QueryEdges edges = QueryEdges::from_lines(q.lines, q.edges.size());
  const DirectionalField native(edges.at_scale(1.0, Channels(kDemoField.channels, q.edges.size())), q.edges.size(),
                                kDemoField);
  SearchScratch scratch;
  const Detections found = search(native, edges, bottle, make_variants(bottle, s, native), s, scratch);
  if (found.detections.empty()) {
    std::fprintf(stderr, "no detection to draw\n");
    return;
  }
  const Detection& best = found.detections.front();
  const double sigma = s.template_scale / best.scale;
  const cv::Size size = edges.scaled_size(sigma);
  const DirectionalField field(edges.at_scale(sigma, Channels(kDemoField.channels, size)), size, kDemoField);
  const TemplateVariant v = make_variant(bottle.templates[0].lines, 0, s.template_scale, best.aspect, best.angle,
                                         field.channels(), field.max_line_pixels());
  cv::Mat cost(size, CV_32F, cv::Scalar(-1.0F));  // -1: the template does not fit there
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const double c = placement_cost(field, v, {x, y}, s);
      if (std::isfinite(c)) cost.at<float>(y, x) = static_cast<float>(c);
    }
  }
  cv::Mat scaled_cost, grey, map;
  cv::resize(cost, scaled_cost, q.edges.size(), 0, 0, cv::INTER_NEAREST);
  scaled_cost.convertTo(grey, CV_8U, 255.0 / 0.5);  // 0 .. 0.5 over the colour scale
  cv::applyColorMap(grey, map, cv::COLORMAP_VIRIDIS);
  map.setTo(cv::Scalar(70, 70, 70), scaled_cost < 0);
  cv::Mat under = (scaled_cost <= s.threshold) & (scaled_cost >= 0);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(under, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  cv::drawContours(map, contours, -1, cv::Scalar(255, 255, 255), 1);
  cv::circle(map, best.box.tl(), 4, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  cv::imwrite(out, map);  // the cost map only: the photo is the data's, not ours to copy
  double lowest = 0;
  cv::minMaxLoc(cost, &lowest, nullptr, nullptr, nullptr, cost >= 0);
  std::printf(
      "cost map of scale %.3f, aspect %.3f written to %s: lowest cost %.4f, %d placements (every pixel) under %.2f\n",
      best.scale, best.aspect, out.c_str(), lowest, cv::countNonZero((cost <= s.threshold) & (cost >= 0)), s.threshold);
}

}  // namespace

int main(int argc, char** argv) {
  const char* threads_env = std::getenv("VP_BENCH_THREADS");
  const int threads = threads_env ? std::max(1, std::atoi(threads_env)) : 2;
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  cv::setNumThreads(1);
  std::printf("vp_fdcm_bench: %d thread(s)\n", threads);
  const Query q = load_query();
  std::vector<std::string> what(argv + 1, argv + argc);
  if (what.size() == 2 && what[0] == "costmap") {
    write_cost_map(q, what[1]);
    return 0;
  }
  if (what.empty()) what = {"field", "demo", "template", "memory"};
  for (const std::string& w : what) {
    if (w == "field")
      bench_field(q);
    else if (w == "demo")
      bench_demo(q);
    else if (w == "template")
      bench_templates(q);
    else if (w == "memory")
      bench_memory(q);
    else if (w == "rebuild")
      bench_rebuild(q);
    else {
      std::fprintf(stderr, "unknown benchmark '%s' (field, demo, template, memory, rebuild)\n", w.c_str());
      return 2;
    }
  }
  return 0;
}
