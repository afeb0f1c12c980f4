// Example config:
//   - id: relative
//     type: pose.Relative
//     in: {first: seat_pose.pose, second: leg_pose.pose}
//
// The rotation that takes part 2 to its pose relative to part 1 (R1ᵀ·R2), beside the paper's
// viewpoint angle differences, flagged when those are not that rotation (relative_pose.hpp).
#include "relative_pose.hpp"
#include "stages.hpp"

namespace vp::pose {

namespace {

class Relative final : public Stage {
 public:
  struct Settings {
    double tolerance = 0.5;
  };

  static void declare(Contract& c) {
    c.doc(
        "The rotation from part 1's estimated pose to part 2's (R1^T R2, with its axis and angle), and the paper's "
        "viewpoint angle differences, flagged when they are not that rotation.");
    c.input<PoseEstimate>("first", "Part 1's pose (pose.Search)");
    c.input<PoseEstimate>("second", "Part 2's pose, matched to the same image");
    c.output<RelativePose>("relative", "Part 2's rotation relative to part 1");
    c.param("tolerance", &Settings::tolerance, 0.5,
            "Degrees within which φ and ψ count as equal (the differences are then exact)")
        .range(0, 180);
  }

  void open(const Params& p) override { s_ = p.settings<Settings>(); }

  void process(Context& ctx) override {
    RelativePose out = relative_pose(ctx.in<PoseEstimate>("first"), ctx.in<PoseEstimate>("second"), s_.tolerance);
    ctx.out("relative", std::move(out));
  }

 private:
  Settings s_;
};

}  // namespace

void register_relative(Registrar& r) { r.stage<Relative>("pose.Relative"); }

}  // namespace vp::pose
