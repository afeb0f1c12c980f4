#include "relative_pose.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace vp::pose {

namespace {

double wrapped(double degrees) {
  double d = std::fmod(degrees, 360.0);
  if (d > 180) d -= 360;
  if (d <= -180) d += 360;
  return d;
}

using Matrix = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

}  // namespace

RelativePose relative_pose(const PoseEstimate& a, const PoseEstimate& b, double tolerance) {
  const Matrix R1(a.R.data()), R2(b.R.data());
  const Matrix R = R1.transpose() * R2;
  const Eigen::AngleAxisd turn{Eigen::Matrix3d(R)};
  RelativePose out;
  Eigen::Map<Matrix>(out.R.data()) = R;
  out.angle = turn.angle() * 180 / M_PI;
  for (int i = 0; i < 3; ++i) out.axis[static_cast<std::size_t>(i)] = turn.axis()(i);
  out.differences = {wrapped(a.theta - b.theta), wrapped(a.phi - b.phi), wrapped(a.psi - b.psi)};
  out.differences_exact = std::abs(out.differences[1]) <= tolerance && std::abs(out.differences[2]) <= tolerance;
  if (!out.differences_exact) {
    out.note =
        "the angle differences are not a rotation here (the parts differ in elevation or roll): use R, the "
        "composition R1^T R2";
  }
  return out;
}

}  // namespace vp::pose
