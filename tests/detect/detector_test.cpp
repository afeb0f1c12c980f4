// Two-stage detection on synthetic drawings: each query, a drawing seen through a homography, is
// matched back to its own drawing (also among look-alikes that differ by their holes), in both
// modes; the unknown rule, a shape with no closed outline, and empty inputs are errors or
// "unknown" as documented.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vp/error.hpp>

#include "detector.hpp"
#include "line_art.hpp"
#include "ray_cast.hpp"

namespace vp::detect {
namespace {

using Outline = std::vector<cv::Point>;

// A part's drawing: black outline and hole circles on white, 400 x 400.
cv::Mat drawing(const Outline& outline, const std::vector<cv::Point>& holes) {
  cv::Mat image(400, 400, CV_8U, cv::Scalar(255));
  cv::polylines(image, std::vector<Outline>{outline}, true, cv::Scalar(0), 2);
  for (const cv::Point& h : holes) cv::circle(image, h, 9, cv::Scalar(0), 2);
  return image;
}

struct Part {
  std::string name;
  cv::Mat image;
};

std::vector<Part> parts() {
  const Outline plank{{60, 170}, {340, 170}, {340, 230}, {60, 230}};
  return {
      {"plank_2", drawing(plank, {{130, 200}, {270, 200}})},
      {"plank_4", drawing(plank, {{95, 200}, {165, 200}, {235, 200}, {305, 200}})},
      {"l_bracket", drawing({{100, 80}, {150, 80}, {150, 270}, {310, 270}, {310, 320}, {100, 320}}, {})},
      {"triangle", drawing({{80, 320}, {320, 320}, {120, 90}}, {{150, 270}})},
      {"panel", drawing({{90, 90}, {310, 90}, {310, 310}, {90, 310}}, {{140, 140}, {260, 260}})},
  };
}

PartTemplates templates_of(const std::vector<Part>& ps) {
  PartTemplates set;
  for (const Part& p : ps) {
    set.templates.push_back(frame_template(p.name, "", drawing_shape(p.image, 128), set));
  }
  return set;
}

// The drawing seen from elsewhere: turned, scaled and tilted by a mild perspective.
QueryView seen(const Part& p, double turn_degrees, const PartTemplates& set) {
  const double a = turn_degrees * M_PI / 180, c = 0.85 * std::cos(a), s = 0.85 * std::sin(a);
  const cv::Matx33d H(c, -s, 200 - (c * 200 - s * 200) + 12, s, c, 200 - (s * 200 + c * 200) - 7, 0.0004, -0.0002, 1);
  cv::Mat warped;
  cv::warpPerspective(p.image, warped, cv::Mat(H), p.image.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                      cv::Scalar(255));
  return frame_view("view0", drawing_shape(warped, 128), set);
}

// The ranking, for a failure's message.
std::string ranking(const Decision& d, const PartTemplates& set) {
  std::string out;
  for (const Score& s : d.ranked) {
    out += " " + set.templates[static_cast<std::size_t>(s.template_index)].part + "(" + std::to_string(s.cost1) + ", " +
           std::to_string(s.cost2) + ")";
  }
  return out;
}

TEST(Detector, EachViewIsMatchedToItsDrawingInBothModes) {
  const std::vector<Part> ps = parts();
  const PartTemplates set = templates_of(ps);
  for (bool direct : {false, true}) {
    DetectSettings s;
    s.direct = direct;
    s.max_cost = 1;
    for (const Part& p : ps) {
      for (double turn : {0.0, 35.0, 160.0}) {
        const Decision d = detect({seen(p, turn, set)}, set, s);
        EXPECT_EQ(d.part, p.name) << (direct ? "direct" : "candidates") << ", turned " << turn << ":"
                                  << ranking(d, set);
        EXPECT_GT(d.robustness, 0) << p.name;
        EXPECT_GT(d.best.iou, 0.8) << p.name << " turned " << turn;
        EXPECT_LT(d.best.cost, DetectSettings{}.max_cost) << p.name << " turned " << turn;  // not unknown
        EXPECT_EQ(std::isnan(d.best.cost1), direct);
        EXPECT_EQ(d.ranked.size(), direct ? ps.size() : 3u);
      }
    }
  }
}

TEST(Detector, TheBestViewDecidesAndIsNamed) {
  const std::vector<Part> ps = parts();
  const PartTemplates set = templates_of(ps);
  // Views of two parts in one set: whichever is decided, its own view decided it.
  std::vector<QueryView> views{seen(ps[0], 10, set), seen(ps[1], 20, set)};
  views[0].name = "blurred";
  views[1].name = "sharp";
  DetectSettings s;
  s.max_cost = 1;
  const Decision both = detect(views, set, s);
  EXPECT_EQ(both.views, (std::vector<std::string>{"blurred", "sharp"}));
  EXPECT_GE(both.best.view, 0);
  EXPECT_EQ(both.views[static_cast<std::size_t>(both.best.view)], both.part == "plank_2" ? "blurred" : "sharp");
}

// Views that cannot be a candidate's best are skipped in the fine stage: the same costs, views and
// robustness as aligning every view, on sets whose views are of different parts and turns.
TEST(Detector, PruningViewsChangesNoCost) {
  const std::vector<Part> ps = parts();
  const PartTemplates set = templates_of(ps);
  DetectSettings pruned, every;
  pruned.max_cost = every.max_cost = 1;
  every.prune_views = false;
  int skipped = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const std::vector<QueryView> views{seen(ps[i], 15, set), seen(ps[(i + 1) % ps.size()], 50, set),
                                       seen(ps[i], 200, set)};
    const Decision a = detect(views, set, pruned), b = detect(views, set, every);
    ASSERT_EQ(a.ranked.size(), b.ranked.size());
    for (std::size_t k = 0; k < a.ranked.size(); ++k) {
      EXPECT_EQ(a.ranked[k].template_index, b.ranked[k].template_index) << ps[i].name << " rank " << k;
      EXPECT_DOUBLE_EQ(a.ranked[k].cost, b.ranked[k].cost) << ps[i].name << " rank " << k;
      EXPECT_EQ(a.ranked[k].view, b.ranked[k].view) << ps[i].name << " rank " << k;
    }
    EXPECT_DOUBLE_EQ(a.robustness, b.robustness) << ps[i].name;
    EXPECT_EQ(b.fine_pairs, 3 * 3) << "every candidate's every view";
    skipped += b.fine_pairs - a.fine_pairs;
  }
  EXPECT_GT(skipped, 0) << "no view was ever skipped: the test shows nothing";
}

TEST(Detector, MirroredViewsMatchOnlyWhenAsked) {
  // An asymmetric part (an L with a hole in one arm) seen in a mirror.
  const Part l{"l_plate",
               drawing({{100, 80}, {150, 80}, {150, 270}, {310, 270}, {310, 320}, {100, 320}}, {{125, 120}})};
  const Part other{"triangle", drawing({{80, 320}, {320, 320}, {120, 90}}, {{150, 270}})};
  const PartTemplates set = templates_of({l, other});
  cv::Mat mirrored;
  cv::flip(l.image, mirrored, 1);
  const QueryView view = frame_view("view0", drawing_shape(mirrored, 128), set);
  DetectSettings s;
  s.max_cost = 1;
  const Decision plain = detect({view}, set, s);
  s.mirror = true;
  const Decision with_mirror = detect({view}, set, s);
  EXPECT_EQ(with_mirror.part, "l_plate") << ranking(with_mirror, set);
  EXPECT_LT(with_mirror.best.cost, 0.5 * plain.ranked.front().cost) << "plain" << ranking(plain, set);
  EXPECT_LT(with_mirror.best.cost, DetectSettings{}.max_cost);
}

TEST(Detector, UnknownWhenTooCostlyOrTooClose) {
  const std::vector<Part> ps = parts();
  const PartTemplates set = templates_of(ps);
  DetectSettings s;
  s.max_cost = 0;  // nothing is cheap enough
  Decision d = detect({seen(ps[3], 0, set)}, set, s);
  EXPECT_EQ(d.part, "unknown");
  EXPECT_NE(d.unknown_reason.find("max_cost"), std::string::npos) << d.unknown_reason;
  EXPECT_EQ(set.templates[static_cast<std::size_t>(d.best.template_index)].part, "triangle");  // still the nearest
  s.max_cost = 1;
  s.min_robustness = 1e6;  // no runner-up is that far behind
  d = detect({seen(ps[3], 0, set)}, set, s);
  EXPECT_EQ(d.part, "unknown");
  EXPECT_NE(d.unknown_reason.find("robustness"), std::string::npos) << d.unknown_reason;
}

TEST(Detector, BadInputsAreErrors) {
  const std::vector<Part> ps = parts();
  const PartTemplates set = templates_of(ps);
  EXPECT_THROW(detect({}, set, {}), Error);
  EXPECT_THROW(detect({seen(ps[0], 0, set)}, PartTemplates{}, {}), Error);
  // A speck encloses too little to be a part.
  cv::Mat speck(300, 300, CV_8U, cv::Scalar(255));
  cv::circle(speck, {150, 150}, 4, cv::Scalar(0), 1);
  EXPECT_THROW(drawing_shape(speck, 128), Error);
  EXPECT_THROW(drawing_shape(cv::Mat(100, 100, CV_8U, cv::Scalar(255)), 128), Error);
}

}  // namespace
}  // namespace vp::detect
