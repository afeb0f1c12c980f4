// Non-maximum suppression by the grid of kept boxes against the plain greedy loop that compares
// each box with every kept one, and the matcher keeping every placement in linear time.
#include <gtest/gtest.h>

#include <chrono>
#include <random>

#include "match.hpp"
#include "suppression.hpp"

namespace vp::fdcm {
namespace {

std::vector<std::size_t> every_kept_box_compared(const std::vector<cv::Rect>& boxes, double t, std::size_t keep) {
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < boxes.size() && kept.size() < keep; ++i) {
    bool overlaps = false;
    for (std::size_t k : kept) overlaps = overlaps || iou(boxes[k], boxes[i]) >= t;
    if (!overlaps) kept.push_back(i);
  }
  return kept;
}

TEST(Suppression, KeepsWhatComparingWithEveryKeptBoxKeeps) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> corner(-40, 300), side(1, 80), shift(-3, 3);
  for (const double t : {0.01, 0.2, 0.5, 0.9, 1.0}) {
    std::vector<cv::Rect> boxes;
    for (int i = 0; i < 3000; ++i) {
      // Clusters of near-copies, as a template's placements about a match make them, and identical ones.
      if (i % 3 != 0 && !boxes.empty()) {
        cv::Rect b = boxes[static_cast<std::size_t>(rng() % boxes.size())];
        if (i % 7 != 0) b += cv::Point(shift(rng), shift(rng));
        boxes.push_back(b);
      } else {
        boxes.emplace_back(corner(rng), corner(rng), side(rng), side(rng));
      }
    }
    for (const std::size_t keep : {std::size_t{5}, std::size_t{100000}}) {
      const std::vector<std::size_t> fast = suppress(boxes, t, keep);
      EXPECT_EQ(fast, every_kept_box_compared(boxes, t, keep)) << "IoU " << t << ", keep " << keep;
      EXPECT_LE(fast.size(), keep);
    }
  }
  EXPECT_TRUE(suppress({}, 0.5, 10).empty());
}

// Every placement of a square kept (threshold 100, IoU 1: only identical boxes suppressed, top_k
// 100,000) on a query 9 times the area (12 times the placements): about the same time per
// detection. Comparing each placement with every kept one made it 12 times as long per detection
// (132 s on one edge map).
TEST(Suppression, KeepingEveryPlacementTakesLinearTime) {
  LineSet t;
  t.size = {20, 20};
  t.segments = {{{0, 0}, {19, 0}}, {{19, 0}, {19, 19}}, {{19, 19}, {0, 19}}, {{0, 19}, {0, 0}}};
  TemplateSet set;
  set.templates.push_back({});
  set.templates.back().lines = t;
  set.templates.back().name = "square";
  SearchSettings s;
  s.threshold = 100;
  s.nms_iou = 1.0;
  s.top_k = 100000;
  s.per_template_k = 100000;
  s.step = 1;
  auto seconds = [&](cv::Size size, std::size_t& detections) {
    LineSet query;
    query.size = size;
    for (const LineSegment& seg : t.segments)
      query.segments.push_back({seg.a + cv::Point2f(10, 10), seg.b + cv::Point2f(10, 10)});
    const QueryEdges edges = QueryEdges::from_lines(query.segments, query.size);
    const DirectionalField native(edges.at_scale(1.0, Channels(60, query.size)), query.size, {60, 30.0, 0.5});
    SearchScratch scratch;
    const auto variants = make_variants(set, s, native);
    double best = 1e300;
    for (int k = 0; k < 3; ++k) {
      const auto start = std::chrono::steady_clock::now();
      detections = search(native, edges, set, variants, s, scratch).detections.size();
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    return best;
  };
  std::size_t small_count = 0, large_count = 0;
  const double small = seconds({120, 90}, small_count), large = seconds({360, 270}, large_count);
  EXPECT_GT(small_count, 5000u) << "every placement is a detection";
  EXPECT_GT(large_count, 10 * small_count);
  // Per detection: about the same time when linear, twelve times it when quadratic.
  const double growth = (large / static_cast<double>(large_count)) / (small / static_cast<double>(small_count));
  EXPECT_LT(growth, 4) << small << " s for " << small_count << " detections, " << large << " s for " << large_count;
}

}  // namespace
}  // namespace vp::fdcm
