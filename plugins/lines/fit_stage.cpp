// Example config:
//   - id: lines
//     type: lines.Fit
//     in: {edges: edges.edges}
//     params: {min_length: 5, max_gap: 2, tolerance: 1}
//
// Edge pixels to straight line segments: what the chamfer matcher rasterises into orientation
// channels, for the photo and for the manual's drawings alike (see fit_lines.hpp, docs/stages.md).
#include "coverage.hpp"
#include "fit_lines.hpp"
#include "stages.hpp"

namespace vp::lines {

namespace {

class FitStage final : public Stage {
 public:
  using Settings = FitSettings;

  static void declare(Contract& c) {
    c.doc(
        "Straight line segments fitted to an edge map: 8-connected chains of edge pixels, split until every pixel is "
        "within 'tolerance' of its segment, least-squares end points, collinear pieces merged across gaps of up to "
        "'max_gap' missing pixels, segments shorter than 'min_length' dropped; longest first (see docs/stages.md).");
    c.input<EdgeMap>("edges", "Edge map (any nonzero pixel is an edge pixel)");
    c.output<LineSet>("lines", "The segments, longest first, with the edge map's size");
    c.output<Measurements>(
        "stats", "edge_pixels, segments, total_length, covered_fraction (edge pixels within 1 px of a segment)");
    c.param("min_length", &Settings::min_length, 5.0, "Shortest segment kept, end point to end point, in pixels")
        .range(0.0, 100000.0);
    c.param("max_gap", &Settings::max_gap, 2.0,
            "Most missing pixels bridged between the facing ends of collinear pieces")
        .range(0.0, 100.0);
    c.param("tolerance", &Settings::tolerance, 1.0,
            "Largest distance, in pixels, of a supporting edge pixel from its segment")
        .range(0.0, 100.0);
  }

  void open(const Params& p) override { s_ = p.settings<Settings>(); }

  void process(Context& ctx) override {
    const EdgeMap& edges = ctx.in<EdgeMap>("edges");
    if (std::string problem = edge_map_problem(edges); !problem.empty()) throw Error(problem);
    LineSet lines;
    const int edge_pixels = edges.edges.empty() ? 0 : cv::countNonZero(edges.edges);
    if (edge_pixels == 0) {
      ctx.warn("the edge map has no edge pixels: no line segments");
    } else {
      lines.segments = fit_lines(edges.edges, s_);
    }
    lines.size = edges.edges.size();
    ctx.out("stats",
            Measurements{}
                .add("edge_pixels", edge_pixels)
                .add("segments", static_cast<double>(lines.segments.size()))
                .add("total_length", total_length(lines))
                .add("covered_fraction", edge_pixels == 0 ? 0.0 : covered_fraction(edges.edges, lines.segments, 1.0)));
    ctx.out("lines", std::move(lines));
  }

 private:
  Settings s_;
};

}  // namespace

void register_fit(Registrar& r) { r.stage<FitStage>("lines.Fit"); }

}  // namespace vp::lines
