// Example config:
//   - id: normal
//     type: shape.Normalize
//     in: {contour: contour.contour, template: drawing_contour.contour}
//     params: {size: 150, margin: 4}
//
// Turns a contour so that its principal orientation matches the template's, trying both θ and
// θ + π (the one whose chamfer cost to the template is lower wins), then crops and scales it to
// the target size (paper, Fig. 3 e-f). Without a template it turns to `template_angle`.
#include <numbers>

#include "normalize.hpp"
#include "principal_axis.hpp"
#include "stages.hpp"

namespace vp::shape {

namespace {

constexpr double kPi = std::numbers::pi;

class NormalizeStage final : public Stage {
 public:
  struct Settings {
    int size = 150;
    int margin = 4;
    double template_angle = 0;  // degrees
  };

  static void declare(Contract& c) {
    c.doc(
        "Turns a contour to a template's orientation (trying theta and theta + pi), crops it to its box plus a margin "
        "and "
        "scales it so that the box's longer side fills `size`. Nothing is cut off by the turn.");
    c.input<Contour>("contour", "The contour to normalise (at least 2 points)");
    c.optional_input<Contour>(
        "template", "The template's contour: its orientation is the target, and its shape picks theta or theta + pi");
    c.output<Contour>("contour", "The normalised contour, at most size x size pixels");
    c.output<Measurements>(
        "transform",
        "angle_deg (fitted), rotation_deg, scale, centre_x/y, origin_x/y (a point p lands at scale * R(rotation) * "
        "(p - centre) + origin), half_turn (1 when theta + pi won), and with a template cost_theta, cost_theta_pi");
    c.param("size", &Settings::size, 150,
            "Longer side of the result in pixels, margins included (paper: ~150 coarse, ~400 fine)")
        .range(8, 8192);
    c.param("margin", &Settings::margin, 4, "Empty pixels around the shape").range(0, 1000);
    c.param("template_angle", &Settings::template_angle, 0.0,
            "Target orientation in degrees when no template is connected (0 = principal axis along +x)")
        .range(-360.0, 360.0);
    c.rule<Settings>("the margins leave room in size", [](const Settings& s) -> ParamProblem {
      if (2 * s.margin + 2 > s.size) {
        return {"margin", std::to_string(s.margin) + " leaves no room in 'size' (" + std::to_string(s.size) + ")"};
      }
      return {};
    });
  }

  void open(const Params& p) override {
    const Settings s = p.settings<Settings>();
    settings_ = {s.size, s.margin};
    template_angle_ = s.template_angle * kPi / 180;
  }

  void process(Context& ctx) override {
    const Contour& contour = ctx.in<Contour>("contour");
    const PrincipalAxis axis = fit_principal_axis(contour.points);
    Measurements transform;
    transform.add("angle_deg", axis.angle * 180 / kPi);
    Normalized best;
    bool half_turn = false;
    if (ctx.has("template")) {
      const Contour& reference = ctx.in<Contour>("template");
      const TemplateFit fit = normalize_to_template(contour, axis.centre, axis.angle, reference,
                                                    fit_principal_axis(reference.points).angle, settings_);
      transform.add("cost_theta", fit.cost_theta).add("cost_theta_pi", fit.cost_theta_pi);
      best = fit.normalized, half_turn = fit.half_turn;
      // The template's shape settles the sense; only a missing axis leaves the turn arbitrary.
      if (axis.elongation < 1.05) ctx.warn("the contour has no dominant axis: the turn is arbitrary");
    } else {
      best = normalize_contour(contour, axis.centre, template_angle_ - axis.angle, settings_);
      if (axis.ambiguous) ctx.warn("the contour has no dominant or no oriented axis: the turn is arbitrary");
    }
    double rotation_deg = std::fmod(best.rotation * 180 / kPi, 360.0);
    if (rotation_deg < 0) rotation_deg += 360;
    if (rotation_deg >= 360) rotation_deg -= 360;  // -1e-15 + 360 rounds to 360
    transform.add("rotation_deg", rotation_deg).add("scale", best.scale);
    transform.add("centre_x", best.centre.x)
        .add("centre_y", best.centre.y)
        .add("origin_x", best.origin.x)
        .add("origin_y", best.origin.y);
    transform.add("half_turn", half_turn ? 1 : 0);
    ctx.out("transform", std::move(transform));
    ctx.out("contour", std::move(best.contour));
  }

 private:
  NormalizeSettings settings_;
  double template_angle_ = 0;
};

}  // namespace

void register_normalize(Registrar& r) { r.stage<NormalizeStage>("shape.Normalize"); }

}  // namespace vp::shape
