// relative_pose: R1ᵀ·R2 of two viewpoints' cameras, and when the paper's angle differences are
// that rotation (a turn about the up axis) and when they are not.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "camera.hpp"
#include "relative_pose.hpp"

namespace vp::pose {
namespace {

PoseEstimate estimate_at(double theta, double phi, double psi) {
  const render::Camera c = render::look_at({0, 0, 0}, {theta, phi, psi}, 5, 100, 64, 64);
  PoseEstimate e;
  e.theta = theta, e.phi = phi, e.psi = psi;
  for (int i = 0; i < 9; ++i) e.R[static_cast<std::size_t>(i)] = c.R(i / 3, i % 3);
  return e;
}

Eigen::Matrix3d matrix(const std::array<double, 9>& r) {
  return Eigen::Matrix<double, 3, 3, Eigen::RowMajor>(r.data());
}

// Equal elevation and roll: the differences are a turn about the up axis by θ1 − θ2, and R is it.
TEST(RelativePose, AzimuthOnlyDifferencesAreTheRotation) {
  const RelativePose r = relative_pose(estimate_at(100, 30, 20), estimate_at(40, 30, 20), 0.5);
  EXPECT_TRUE(r.differences_exact);
  EXPECT_NEAR(r.differences[0], 60, 1e-9);
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(60 * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((matrix(r.R) - expected).norm(), 1e-9);
  EXPECT_NEAR(r.angle, 60, 1e-6);
  EXPECT_NEAR(std::abs(r.axis[2]), 1, 1e-9);
}

// Different elevations: R still takes part 2's frame to part 1's (R1·R = R2), the differences are
// flagged, and they wrap across the seam (10° − 350° is 20°).
TEST(RelativePose, OtherDifferencesAreFlaggedAndRStillComposes) {
  const PoseEstimate a = estimate_at(10, 60, 0), b = estimate_at(350, 20, 45);
  const RelativePose r = relative_pose(a, b, 0.5);
  EXPECT_FALSE(r.differences_exact);
  EXPECT_FALSE(r.note.empty());
  EXPECT_NEAR(r.differences[0], 20, 1e-9);
  EXPECT_NEAR(r.differences[2], -45, 1e-9);
  EXPECT_LT((matrix(a.R) * matrix(r.R) - matrix(b.R)).norm(), 1e-9);
  EXPECT_NEAR(std::abs(matrix(r.R).determinant()), 1, 1e-9);
}

}  // namespace
}  // namespace vp::pose
