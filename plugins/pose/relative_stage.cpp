// Example config:
//   - id: relative
//     type: pose.Relative
//     in: {first: seat_pose.pose, second: leg_pose.pose}
//
// The rotation that takes part 2 to its pose relative to part 1, from their poses matched to one
// manual image (paper 000, section IV): a camera sees part k as R_k (model to camera), so part 2's
// model frame in part 1's is R1ᵀ·R2 — what a robot holding part 1 fixed turns part 2 by from the
// shared initial pose. The paper subtracts the viewpoint angles instead, (θ1 − θ2, φ1 − φ2,
// ψ1 − ψ2); both are reported, and the differences are flagged as exact only when they are a pure
// turn about the up axis (equal φ and ψ), the one case where they compose like rotations.
#include <Eigen/Geometry>
#include <cmath>

#include "stages.hpp"

namespace vp::pose {

namespace {

double wrapped(double degrees) {
  double d = std::fmod(degrees, 360.0);
  if (d > 180) d -= 360;
  if (d <= -180) d += 360;
  return d;
}

using Matrix = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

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
    const PoseEstimate& a = ctx.in<PoseEstimate>("first");
    const PoseEstimate& b = ctx.in<PoseEstimate>("second");
    const Matrix R1(a.R.data()), R2(b.R.data());
    const Matrix R = R1.transpose() * R2;
    const Eigen::AngleAxisd turn{Eigen::Matrix3d(R)};
    RelativePose out;
    Eigen::Map<Matrix>(out.R.data()) = R;
    out.angle = turn.angle() * 180 / M_PI;
    for (int i = 0; i < 3; ++i) out.axis[static_cast<std::size_t>(i)] = turn.axis()(i);
    out.differences = {wrapped(a.theta - b.theta), wrapped(a.phi - b.phi), wrapped(a.psi - b.psi)};
    out.differences_exact =
        std::abs(out.differences[1]) <= s_.tolerance && std::abs(out.differences[2]) <= s_.tolerance;
    if (!out.differences_exact) {
      out.note =
          "the angle differences are not a rotation here (the parts differ in elevation or roll): use R, the "
          "composition R1^T R2";
    }
    ctx.out("relative", std::move(out));
  }

 private:
  Settings s_;
};

}  // namespace

void register_relative(Registrar& r) { r.stage<Relative>("pose.Relative"); }

}  // namespace vp::pose
