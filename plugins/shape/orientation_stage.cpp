// Example config:
//   - id: axis
//     type: shape.Orientation
//     in: {contour: contour.contour}
//
// The object's centre and principal orientation in the image (paper, Fig. 3 d), from the moments
// of its contour points.
#include <numbers>

#include "principal_axis.hpp"
#include "stages.hpp"

namespace vp::shape {

namespace {

class OrientationStage final : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Centre and principal orientation of a contour (second moments of its points; the third moment picks the "
        "sense).");
    c.input<Contour>("contour", "At least 2 points");
    c.output<Measurements>(
        "axis",
        "centre_x, centre_y, angle_deg in [0, 360), elongation (null for a straight line: infinite), ambiguous "
        "(1 when no axis dominates or the shape is symmetric along it)");
  }

  void process(Context& ctx) override {
    const PrincipalAxis axis = fit_principal_axis(ctx.in<Contour>("contour").points);
    if (axis.ambiguous) ctx.warn("the contour has no dominant or no oriented axis: its angle is arbitrary");
    ctx.out("axis", Measurements{}
                        .add("centre_x", axis.centre.x)
                        .add("centre_y", axis.centre.y)
                        .add("angle_deg", axis.angle * 180 / std::numbers::pi)
                        .add("elongation", axis.elongation)
                        .add("ambiguous", axis.ambiguous ? 1 : 0));
  }
};

}  // namespace

void register_orientation(Registrar& r) { r.stage<OrientationStage>("shape.Orientation"); }

}  // namespace vp::shape
