// Example config:
//   - id: warp
//     type: geom.QuadrantHomography
//     in: {contour: contour.contour, reference: template_contour.contour}
//
// Paper 000's homography (section III-B, Fig. 4): the query contour turned towards the
// template's view through the farthest Shi-Tomasi corner in each quadrant of each shape's axis
// frame; a degenerate case falls back to the similarity that aligns centres, axes and sizes.
#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>

#include "quadrant_homography.hpp"
#include "stages.hpp"

namespace vp::geom {

namespace {

// The contour's pixels through H, in the reference's image (points that land outside it dropped),
// row-major with one orientation per pixel, as a vp.Contour holds them.
Contour warp_contour(const Contour& c, const Homography& h) {
  struct Warped {
    cv::Point pixel;
    float orientation;
  };
  std::vector<Warped> warped;
  const cv::Rect bounds({0, 0}, h.to_size);
  const double tangent_step = 2.0;  // pixels along the tangent: where the orientation is read after warping
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    const cv::Point2d p(c.points[i]);
    const cv::Point2d d(std::cos(c.orientations[i]) * tangent_step, std::sin(c.orientations[i]) * tangent_step);
    const cv::Point2d q = apply(h, p), a = apply(h, p - d), b = apply(h, p + d);
    const cv::Point pixel(cvRound(q.x), cvRound(q.y));
    if (!bounds.contains(pixel)) continue;
    double angle = std::atan2(b.y - a.y, b.x - a.x);
    if (angle < 0) angle += CV_PI;
    if (angle >= CV_PI) angle -= CV_PI;
    warped.push_back({pixel, static_cast<float>(angle)});
  }
  auto row_major = [](const Warped& a, const Warped& b) {
    return a.pixel.y != b.pixel.y ? a.pixel.y < b.pixel.y : a.pixel.x < b.pixel.x;
  };
  std::stable_sort(warped.begin(), warped.end(), row_major);
  Contour out;
  out.size = h.to_size;
  for (const Warped& w : warped) {
    if (!out.points.empty() && out.points.back() == w.pixel) continue;  // the first to land on a pixel keeps it
    out.points.push_back(w.pixel);
    out.orientations.push_back(w.orientation);
  }
  return out;
}

class QuadrantHomographyStage final : public Stage {
 public:
  struct Settings {
    int max_corners = 64;
    double quality = 0.05, min_distance = 5, snap_radius = 15;
    double max_area_ratio = 4, max_anisotropy = 4, max_distortion = 4;
  };

  static void declare(Contract& c) {
    c.doc(
        "Homography turning the contour towards the reference contour's view, from the farthest Shi-Tomasi corner in "
        "each quadrant of each shape's centre-and-axis frame (paper 000, Fig. 4). When a quadrant is empty, the points "
        "are repeated or collinear, or the homography mirrors, squashes, collapses or over-stretches the shape, it "
        "falls back to the similarity aligning centres, axes and sizes, and warns with the reason.");
    c.input<Contour>("contour", "The query's contour");
    c.input<Contour>("reference", "The template's contour: the view to turn towards");
    c.output<Homography>("homography", "H from contour pixels onto reference pixels; method, fallback");
    c.output<Contour>("warped", "The contour through H, in the reference's image");
    c.param("max_corners", &Settings::max_corners, 64, "Shi-Tomasi corners per contour, at most").range(4, 10000);
    c.param("quality", &Settings::quality, 0.05, "Corner response, as a fraction of the strongest").range(1e-4, 1.0);
    c.param("min_distance", &Settings::min_distance, 5.0, "Pixels between corners").range(0.0, 1000.0);
    c.param("snap_radius", &Settings::snap_radius, 15.0,
            "Pixels: each chosen corner moves to the contour pixel farthest from the centre this close to it")
        .range(0.0, 1000.0);
    c.param("max_area_ratio", &Settings::max_area_ratio, 4.0,
            "The warped shape's area against the reference's, either way, at most")
        .range(1.0, 1e6);
    c.param("max_anisotropy", &Settings::max_anisotropy, 4.0,
            "Condition number of H's local linear map across the shape (how much it squashes a direction), at most")
        .range(1.0, 1e6);
    c.param("max_distortion", &Settings::max_distortion, 4.0,
            "Largest over smallest local area scale of H across the shape (perspective), at most")
        .range(1.0, 1e6);
  }

  void open(const Params& p) override {
    const auto s = p.settings<Settings>();
    s_.corners = {s.max_corners, s.quality, s.min_distance, s.snap_radius};
    s_.limits = {s.max_area_ratio, s.max_anisotropy, s.max_distortion};
  }

  void process(Context& ctx) override {
    const Contour& query = ctx.in<Contour>("contour");
    const Contour& reference = ctx.in<Contour>("reference");
    for (const Contour* c : {&query, &reference}) {
      if (std::string problem = contour_problem(*c); !problem.empty()) throw Error(problem);
      if (c->points.size() < 2) throw Error("a contour has fewer than 2 points: no shape to align");
    }
    Homography h = quadrant_homography(query, reference, s_);
    if (!h.fallback.empty()) ctx.warn("quadrant-corner homography fell back to the similarity: " + h.fallback);
    ctx.out("warped", warp_contour(query, h));
    ctx.out("homography", std::move(h));
  }

 private:
  QuadrantSettings s_;
};

}  // namespace

void register_quadrant_homography(Registrar& r) { r.stage<QuadrantHomographyStage>("geom.QuadrantHomography"); }

}  // namespace vp::geom
