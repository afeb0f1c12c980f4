// Reference parity on the FDCM demo data (label realdata), with the reference demo's parameters
// (../shared/data/PROVENANCE.md): on the shipped edge maps the detections under the threshold
// are the reference's (ray: its box; four: 4, pale: 2, ceazanne: 1, each on one of our labelled
// bottles, tests/fdcm/data/bottle_boxes.yaml); from the raw photos through edges.Canny with the
// shipped settings the same bottles must still be found. Also the prefix-sum cost against the
// definition for the real template on a real query.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>
#include <cmath>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "canny.hpp"
#include "fit_lines.hpp"
#include "gray8.hpp"
#include "match.hpp"
#include "support/edge_settings.hpp"
#include "support/fdcm_demo.hpp"
#include "support/real_data.hpp"
#include "suppression.hpp"
#include "template_files.hpp"

namespace vp::test {
namespace {

namespace fs = std::filesystem;
using namespace vp::fdcm;

const FieldSettings& kField = kDemoField;
const lines::FitSettings& kQueryFit = kDemoQueryFit;

std::map<std::string, std::vector<cv::Rect>> labels() {
  std::map<std::string, std::vector<cv::Rect>> out;
  for (const auto& entry : YAML::LoadFile(VP_FDCM_LABELS)) {
    for (const auto& box : entry.second)
      out[entry.first.as<std::string>()].push_back(
          {box[0].as<int>(), box[1].as<int>(), box[2].as<int>(), box[3].as<int>()});
  }
  return out;
}

Detections detect(const cv::Mat& edges, const TemplateSet& bottle) {
  const QueryEdges query = QueryEdges::from_lines(lines::fit_lines(edges, kQueryFit), edges.size());
  const DirectionalField field(query.at_scale(1.0, Channels(kField.channels, edges.size())), edges.size(), kField);
  SearchScratch scratch;
  const SearchSettings s = demo_search();
  return search(field, query, bottle, make_variants(bottle, s, field), s, scratch);
}

// How many detections lie on a distinct labelled box (IoU >= 0.5), matched greedily best first.
int on_labels(const Detections& found, std::vector<cv::Rect> boxes) {
  int hits = 0;
  for (const Detection& d : found.detections) {
    auto best = boxes.end();
    double best_iou = 0.5;
    for (auto it = boxes.begin(); it != boxes.end(); ++it) {
      if (const double v = iou(d.box, *it); v >= best_iou) best_iou = v, best = it;
    }
    if (best != boxes.end()) {
      ++hits;
      boxes.erase(best);
    }
  }
  return hits;
}

TemplateSet bottle_template() {
  TemplateSet set;
  LineTemplate t;
  t.file = (data_dir() / "fdcm_liu" / "handdrawn_bottle.txt").string();
  t.name = "handdrawn_bottle";
  t.lines = read_segment_file(t.file);
  set.templates.push_back(t);
  return set;
}

const std::map<std::string, int> kReferenceCounts = {{"ray", 1}, {"four", 4}, {"pale", 2}, {"ceazanne", 1}};

TEST(FdcmRealData, ShippedEdgeMapsGiveTheReferenceDetections) {
  REQUIRE_DATA("fdcm_liu/ray_edges.pgm");
  const TemplateSet bottle = bottle_template();
  const auto boxes = labels();
  for (const auto& [name, count] : kReferenceCounts) {
    const cv::Mat map = cv::imread((data_dir() / "fdcm_liu" / (name + "_edges.pgm")).string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(map.empty()) << name;
    const Detections found = detect(map > 0, bottle);
    EXPECT_EQ(static_cast<int>(found.detections.size()), count) << name;
    EXPECT_EQ(on_labels(found, boxes.at(name)), count) << name << ": every detection on its own labelled bottle";
    if (name == "ray" && !found.detections.empty()) {
      EXPECT_GE(iou(found.detections.front().box, boxes.at("ray").front()), 0.8);
      EXPECT_NEAR(found.detections.front().cost, 0.084, 0.005) << "the reference's cost there";  // measured 0.0837
    }
  }
}

TEST(FdcmRealData, RawPhotosThroughTheEdgeStageFindTheSameBottles) {
  REQUIRE_DATA("fdcm_liu/ray.jpg");
  const TemplateSet bottle = bottle_template();
  const auto boxes = labels();
  int survived = 0, total = 0;
  for (const auto& [name, count] : kReferenceCounts) {
    const cv::Mat photo = cv::imread((data_dir() / "fdcm_liu" / (name + ".jpg")).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(photo.empty()) << name;
    const Detections found =
        detect(edges::canny_edges(edges::to_gray8(photo), shipped_canny_settings()).map.edges, bottle);
    const int hits = on_labels(found, boxes.at(name));
    std::printf("%s: %d of %d reference detections found from the photo (%zu detections)\n", name.c_str(), hits, count,
                found.detections.size());
    survived += hits;
    total += count;
  }
  EXPECT_EQ(survived, total) << "measured 8 of 8 with the shipped Canny settings";
}

TEST(FdcmRealData, PrefixSumCostEqualsTheDefinitionForTheRealTemplate) {
  REQUIRE_DATA("fdcm_liu/ray_edges.pgm");
  const TemplateSet bottle = bottle_template();
  const cv::Mat map = cv::imread((data_dir() / "fdcm_liu" / "ray_edges.pgm").string(), cv::IMREAD_GRAYSCALE) > 0;
  const Channels channels(kField.channels, map.size());
  const ChannelPixels edges = rasterize(lines::fit_lines(map, kQueryFit), map.size(), channels);
  const DirectionalField field(edges, map.size(), kField);
  const TemplateVariant v =
      make_variant(bottle.templates[0].lines, 0, 0.6761 * 1.2 * 1.2, 1.1, 0.0, channels, field.max_line_pixels());
  for (cv::Point at : {cv::Point(160, 80), cv::Point(5, 3), cv::Point(400, 120), cv::Point(250, 40)}) {
    double sum = 0;
    for (const PlacedSegment& seg : v.segments) {
      cv::Point p = seg.start + at;
      for (int i = 0; i <= seg.steps; ++i) {
        double best = kField.truncation;
        for (int j = 0; j < channels.count(); ++j) {
          for (const cv::Point& u : edges.pixels[static_cast<std::size_t>(j)]) {
            best = std::min(best, std::min(kField.truncation, std::hypot(p.x - u.x, p.y - u.y)) +
                                      kField.direction_cost * channels.circular_distance(seg.channel, j));
          }
        }
        sum += best;
        if (i < seg.steps) p = channels.lines(seg.channel).advance(p, 1, map.cols);
      }
    }
    EXPECT_NEAR(placement_cost(field, v, at, demo_search()), sum / (kField.truncation * v.pixels),
                0.5 / field.unit() / kField.truncation)
        << at;
  }
}

}  // namespace
}  // namespace vp::test
