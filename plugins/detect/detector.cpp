#include "detector.hpp"

#include <tbb/parallel_for.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <vp/error.hpp>

namespace vp::detect {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

OrientedPoints every_fourth(const OrientedPoints& in) {
  OrientedPoints out;
  for (std::size_t i = 0; i < in.size(); i += 4) {
    out.points.push_back(in.points[i]);
    out.orientations.push_back(in.orientations[i]);
  }
  return out;
}

// A small similarity about a frame's centre: the local search's step.
struct Nudge {
  double dx = 0, dy = 0, angle = 0, log_scale = 0;

  [[nodiscard]] cv::Matx33d matrix(cv::Point2d c) const {
    const double s = std::exp(log_scale), ca = std::cos(angle) * s, sa = std::sin(angle) * s;
    return {ca, -sa, c.x + dx - (ca * c.x - sa * c.y), sa, ca, c.y + dy - (sa * c.x + ca * c.y), 0, 0, 1};
  }
};

// Two shapes in their frames and a map M from the query's frame into the template's: the query's
// points mapped once (their tangents exactly), the template's points with their tangents as the
// query's frame sees them. A nudge D in the template's frame then costs lookups only.
class Pairing {
 public:
  Pairing(const ShapeFrame& query, const ShapeFrame& templ, const cv::Matx33d& M)
      : query_(query), templ_(templ), M_(M), M_inv_(M.inv()) {
    full_.forward = map_points(query.points(), M);
    full_.backward.points = templ.points().points;
    full_.backward.orientations = map_points(templ.points(), M_inv_).orientations;
    sparse_.forward = every_fourth(full_.forward);
    sparse_.backward = every_fourth(full_.backward);
    const double det = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
    turn_sense_ = det < 0 ? 1.0 : -1.0;
  }

  // The chamfer cost both ways, the query's frame nudged by D within the template's; on a quarter
  // of the points when `sparse`.
  [[nodiscard]] double cost(const Nudge& n, bool sparse = false) const {
    const Points& p = sparse ? sparse_ : full_;
    const cv::Matx33d D = n.matrix(templ_.centre());
    const double forward = directional_cost(p.forward, D, n.angle, templ_);
    const double backward = directional_cost(p.backward, M_inv_ * D.inv(), turn_sense_ * n.angle, query_);
    return 0.5 * (forward + backward);
  }

  // Coordinate descent over the nudge's four numbers: at each step size, rounds of trying every
  // number one step either way, until a round gains nothing worth having (or 8 rounds); then
  // the steps are halved, `halvings` times. The first `sparse_halvings` cost a quarter of the
  // points: the large steps only need to find the basin.
  [[nodiscard]] std::pair<double, Nudge> refine(double shift_step, double angle_step, double scale_step, int halvings,
                                                int sparse_halvings = 0) const {
    Nudge best;
    bool sparse = sparse_halvings > 0;
    double best_cost = cost(best, sparse);
    double steps[4] = {shift_step, shift_step, angle_step, scale_step};
    for (int halving = 0; halving < halvings; ++halving) {
      if (sparse && halving >= sparse_halvings) {
        sparse = false;
        best_cost = cost(best);
      }
      for (int round = 0; round < 8; ++round) {
        const double before = best_cost;
        for (int k = 0; k < 4; ++k) {
          for (double sign : {1.0, -1.0}) {
            Nudge trial = best;
            double* field[4] = {&trial.dx, &trial.dy, &trial.angle, &trial.log_scale};
            *field[k] += sign * steps[k];
            const double c = cost(trial, sparse);
            if (c < best_cost) {
              best_cost = c;
              best = trial;
              break;  // the other sign cannot help too
            }
          }
        }
        if (before - best_cost < 1e-3 * before) break;
      }
      for (double& s : steps) s /= 2;
    }
    if (sparse) best_cost = cost(best);
    return {best_cost, best};
  }

  [[nodiscard]] const cv::Matx33d& map() const { return M_; }

 private:
  const ShapeFrame& query_;
  const ShapeFrame& templ_;
  cv::Matx33d M_, M_inv_;
  // The query's points mapped into the template's frame, the template's with their tangents as the
  // query's frame sees them.
  struct Points {
    OrientedPoints forward, backward;
  };
  Points full_, sparse_;
  double turn_sense_ = -1;
};

cv::Matx33d turn_about(cv::Point2d c, double angle, bool mirror) {
  const double ca = std::cos(angle), sa = std::sin(angle), m = mirror ? -1.0 : 1.0;
  // R(angle) · diag(1, m) about c: mirror across the frame's axis line first.
  return {ca, -sa * m, c.x - (ca * c.x - sa * m * c.y), sa, ca * m, c.y - (sa * c.x + ca * m * c.y), 0, 0, 1};
}

struct Aligned {
  double cost = 1;
  cv::Matx33d map = cv::Matx33d::eye();  // the query's frame -> the template's
};

// cost1: the query's outline turned onto the template's axis (both senses, and mirrored if asked;
// all round in 22.5° steps when either axis is ambiguous), the best start refined.
Aligned coarse_align(const QueryView& view, const PartTemplate& t, const DetectSettings& s) {
  const ShapeFrame& q = *view.coarse;
  const ShapeFrame& f = *t.coarse;
  std::vector<double> turns{0, M_PI};
  if (view.shape.ambiguous_axis || t.shape.ambiguous_axis) {
    turns.clear();
    for (int k = 0; k < 16; ++k) turns.push_back(k * M_PI / 8);
  }
  std::vector<Pairing> starts;
  for (bool mirror : {false, true}) {
    if (mirror && !s.mirror) continue;
    for (double turn : turns) starts.emplace_back(q, f, turn_about(f.centre(), turn, mirror));
  }
  std::vector<double> at_start;
  for (const Pairing& p : starts) at_start.push_back(p.cost({}));
  const std::size_t first =
      static_cast<std::size_t>(std::min_element(at_start.begin(), at_start.end()) - at_start.begin());
  // Only the best start is refined (refining the runner-up too, when close, changed no decision
  // on the example kit and cost 40 % of the evaluations).
  Aligned best{at_start[first], starts[first].map()};
  const auto [cost, nudge] = starts[first].refine(0.03 * f.size(), 0.1, 0.06, 2);
  if (cost < best.cost) best = {cost, nudge.matrix(f.centre()) * starts[first].map()};
  return best;
}

Contour outline_contour(const PartShape& shape) {
  Contour c;
  c.size = shape.size;
  for (std::size_t i = 0; i < shape.outline.size(); ++i) {
    const cv::Point p(static_cast<int>(std::lround(shape.outline.points[i].x)),
                      static_cast<int>(std::lround(shape.outline.points[i].y)));
    c.points.push_back(p);
    c.orientations.push_back(shape.outline.orientations[i]);
  }
  return c;
}

struct Fine {
  double cost = 1;
  Homography homography;  // the view's image onto the drawing's, refined
};

// A turn of the template's image about the centre of its part.
cv::Matx33d turn_about_part(const PartShape& shape, double angle) { return turn_about(shape.centre, angle, false); }

// cost2: the view's edges warped into the template's fine frame — by the quadrant-corner
// homography, that homography turned by a half turn (the corners pair up either way for a shape
// symmetric along its axis) and by quarter turns when either axis is ambiguous (a square's
// corners pair up four ways), and by the coarse alignment's similarity when there is one — the
// two best starts refined, costed both ways.
Fine fine_align(const QueryView& view, const PartTemplate& t, const std::optional<cv::Matx33d>& coarse_map,
                const DetectSettings& s) {
  const ShapeFrame& q = *view.fine;
  const ShapeFrame& f = *t.fine;
  const Homography corners = geom::quadrant_homography(*view.quadrant, *t.quadrant, s.homography_limits);
  std::vector<Homography> starts{corners};
  const int turns = view.shape.ambiguous_axis || t.shape.ambiguous_axis ? 4 : 2;
  for (int k = 1; k < turns; ++k) {
    Homography turned = corners;
    turned.H = turn_about_part(t.shape, 2 * M_PI * k / turns) * corners.H;
    starts.push_back(turned);
  }
  if (coarse_map) {
    Homography similar = corners;
    similar.H = t.coarse->from_image().inv() * *coarse_map * view.coarse->from_image();
    similar.method = "coarse alignment";
    similar.fallback.clear();
    starts.push_back(similar);
  }
  std::vector<Pairing> pairings;
  std::vector<double> at_start;
  for (const Homography& start : starts) {
    pairings.emplace_back(q, f, f.from_image() * start.H * q.from_image().inv());
    at_start.push_back(pairings.back().cost({}));
  }
  std::vector<std::size_t> order(starts.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return at_start[a] < at_start[b]; });
  Fine best;
  for (std::size_t i = 0; i < std::min<std::size_t>(2, order.size()); ++i) {
    const Pairing& pairing = pairings[order[i]];
    const auto [cost, nudge] = pairing.refine(0.02 * f.size(), 0.05, 0.04, 4, 2);
    if (i > 0 && cost >= best.cost) continue;
    best.cost = cost;
    best.homography = starts[order[i]];
    best.homography.H = f.from_image().inv() * nudge.matrix(f.centre()) * pairing.map() * q.from_image();
    best.homography.H *= 1.0 / best.homography.H(2, 2);
  }
  return best;
}

double region_iou(const QueryView& view, const PartTemplate& t, const Homography& h) {
  cv::Mat warped;
  cv::warpPerspective(view.shape.mask, warped, cv::Mat(h.H), t.shape.mask.size(), cv::INTER_NEAREST);
  const double both = cv::countNonZero(warped & t.shape.mask), either = cv::countNonZero(warped | t.shape.mask);
  return either > 0 ? both / either : 0.0;
}

double fused(const std::vector<double>& per_view, Fusion fusion, int* best_view) {
  double lowest = std::numeric_limits<double>::infinity(), sum = 0;
  int n = 0;
  for (std::size_t v = 0; v < per_view.size(); ++v) {
    if (std::isnan(per_view[v])) continue;
    sum += per_view[v];
    ++n;
    if (per_view[v] < lowest) {
      lowest = per_view[v];
      *best_view = static_cast<int>(v);
    }
  }
  if (n == 0) return kNotComputed;
  return fusion == Fusion::best_view ? lowest : sum / n;
}

}  // namespace

QueryView frame_view(std::string name, PartShape shape, const PartTemplates& templates, FrameStorage storage) {
  QueryView view{std::move(name), std::move(shape), nullptr, nullptr, nullptr};
  view.coarse =
      std::make_shared<const ShapeFrame>(view.shape, view.shape.outline, templates.coarse, std::move(storage.coarse));
  view.fine = std::make_shared<const ShapeFrame>(view.shape, view.shape.edges, templates.fine, std::move(storage.fine));
  view.quadrant = std::make_shared<const geom::QuadrantShape>(
      geom::prepare_quadrant_shape(outline_contour(view.shape), templates.corners, false));
  return view;
}

PartTemplate frame_template(std::string part, std::string file, PartShape shape, const PartTemplates& templates) {
  PartTemplate t{std::move(part), std::move(file), std::move(shape), nullptr, nullptr, nullptr};
  t.coarse = std::make_shared<const ShapeFrame>(t.shape, t.shape.outline, templates.coarse);
  t.fine = std::make_shared<const ShapeFrame>(t.shape, t.shape.edges, templates.fine);
  t.quadrant = std::make_shared<const geom::QuadrantShape>(
      geom::prepare_quadrant_shape(outline_contour(t.shape), templates.corners, true));
  return t;
}

Decision detect(const std::vector<QueryView>& views, const PartTemplates& templates, const DetectSettings& s) {
  if (views.empty()) throw Error("no view of the query set has a usable outline");
  if (templates.templates.empty()) throw Error("no templates to choose among");
  const std::size_t n_templates = templates.templates.size(), n_views = views.size();
  Decision d;
  d.direct = s.direct;
  for (const QueryView& v : views) d.views.push_back(v.name);

  // Coarse: cost1 for every (view, template); the candidates by fused cost1.
  std::vector<std::vector<double>> cost1(n_templates, std::vector<double>(n_views, kNotComputed));
  std::vector<std::vector<std::optional<cv::Matx33d>>> coarse_maps(n_templates,
                                                                   std::vector<std::optional<cv::Matx33d>>(n_views));
  std::vector<std::size_t> candidates(n_templates);
  std::iota(candidates.begin(), candidates.end(), 0);
  const Clock::time_point coarse_start = Clock::now();
  if (!s.direct) {
    // Every (template, view) pair on its own: they share nothing but read-only frames.
    tbb::parallel_for(std::size_t{0}, n_templates * n_views, [&](std::size_t pair) {
      const std::size_t t = pair / n_views, v = pair % n_views;
      const Aligned aligned = coarse_align(views[v], templates.templates[t], s);
      cost1[t][v] = aligned.cost;
      coarse_maps[t][v] = aligned.map;
    });
    std::vector<double> fused_cost1(n_templates);
    for (std::size_t t = 0; t < n_templates; ++t) {
      int unused = -1;
      fused_cost1[t] = fused(cost1[t], s.fusion, &unused);
    }
    std::sort(candidates.begin(), candidates.end(),
              [&](std::size_t a, std::size_t b) { return fused_cost1[a] < fused_cost1[b]; });
    candidates.resize(std::min<std::size_t>(candidates.size(), static_cast<std::size_t>(std::max(1, s.candidates))));
  }
  d.coarse_ms = ms_since(coarse_start);

  // Fine: cost2 and the combined cost for every (view, candidate).
  const Clock::time_point fine_start = Clock::now();
  std::vector<Fine> fines(candidates.size() * n_views);
  std::vector<char> computed(fines.size(), 0);
  auto align_pairs = [&](const std::vector<std::size_t>& pairs) {
    tbb::parallel_for(std::size_t{0}, pairs.size(), [&](std::size_t i) {
      const std::size_t pair = pairs[i], t = candidates[pair / n_views], v = pair % n_views;
      fines[pair] = fine_align(views[v], templates.templates[t], coarse_maps[t][v], s);
      computed[pair] = 1;
    });
    d.fine_pairs += static_cast<int>(pairs.size());
  };
  if (s.direct || s.fusion != Fusion::best_view || !s.prune_views) {
    std::vector<std::size_t> all(fines.size());
    std::iota(all.begin(), all.end(), 0);
    align_pairs(all);
  } else {
    // A candidate's cost is its best view's, and a view costs at least α·cost1 there (cost2 >= 0):
    // each candidate's view of lowest cost1 first, then only the views that could still beat it.
    // Exact: every candidate's cost (so the decision and the robustness) is what aligning every
    // view would give.
    std::vector<std::size_t> first, rest;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const std::vector<double>& c1 = cost1[candidates[c]];
      first.push_back(c * n_views + static_cast<std::size_t>(std::min_element(c1.begin(), c1.end()) - c1.begin()));
    }
    align_pairs(first);
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const std::size_t t = candidates[c], f = first[c];
      const double so_far = s.alpha * cost1[t][f % n_views] + s.beta * fines[f].cost;
      for (std::size_t v = 0; v < n_views; ++v) {
        if (c * n_views + v != f && s.alpha * cost1[t][v] < so_far) rest.push_back(c * n_views + v);
      }
    }
    align_pairs(rest);
  }
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const std::size_t t = candidates[c];
    std::vector<double> cost2(n_views, kNotComputed), cost(n_views, kNotComputed);
    std::vector<Homography> homographies(n_views);
    for (std::size_t v = 0; v < n_views; ++v) {
      if (!computed[c * n_views + v]) continue;  // could not have been the candidate's best view
      const Fine& fine = fines[c * n_views + v];
      cost2[v] = fine.cost;
      homographies[v] = fine.homography;
      cost[v] = s.direct ? fine.cost : s.alpha * cost1[t][v] + s.beta * fine.cost;
    }
    Score score;
    score.template_index = static_cast<int>(t);
    score.cost = fused(cost, s.fusion, &score.view);
    int unused = -1;
    if (s.fusion == Fusion::best_view) {
      score.cost1 = cost1[t][static_cast<std::size_t>(score.view)];
      score.cost2 = cost2[static_cast<std::size_t>(score.view)];
    } else {
      score.cost1 = s.direct ? kNotComputed : fused(cost1[t], Fusion::mean, &unused);
      score.cost2 = fused(cost2, Fusion::mean, &unused);
    }
    score.homography = homographies[static_cast<std::size_t>(score.view)];
    d.ranked.push_back(score);
  }
  std::sort(d.ranked.begin(), d.ranked.end(), [](const Score& a, const Score& b) { return a.cost < b.cost; });
  for (Score& score : d.ranked) {
    score.iou = region_iou(views[static_cast<std::size_t>(score.view)],
                           templates.templates[static_cast<std::size_t>(score.template_index)], score.homography);
  }
  d.fine_ms = ms_since(fine_start);

  d.best = d.ranked.front();
  if (d.ranked.size() > 1) d.robustness = (d.ranked[1].cost - d.best.cost) / std::max(1e-9, d.best.cost);
  d.part = templates.templates[static_cast<std::size_t>(d.best.template_index)].part;
  if (d.best.cost > s.max_cost) {
    d.unknown_reason = "its cost " + std::to_string(d.best.cost) + " is over max_cost " + std::to_string(s.max_cost);
  } else if (d.robustness < s.min_robustness) {
    d.unknown_reason = "its robustness " + std::to_string(d.robustness) + " is under min_robustness " +
                       std::to_string(s.min_robustness);
  }
  if (!d.unknown_reason.empty()) d.part = "unknown";
  return d;
}

}  // namespace vp::detect
