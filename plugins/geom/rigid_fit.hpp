#pragma once
// A rigid transform from 3D–3D correspondences: Umeyama's least squares without scale (Horn's
// problem, the paper's coarse pose), inside RANSAC that rejects near-collinear samples, stops when
// its adaptive iteration count is reached, and refits on the inliers. And the paper's MSD metric.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace vp::geom {

// x ↦ R·x + t.
struct RigidTransform {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();

  [[nodiscard]] Eigen::Vector3d operator()(const Eigen::Vector3d& x) const { return R * x + t; }
};

// The R, t that minimise Σ‖R·fromᵢ + t − toᵢ‖² (Umeyama 1991, scale fixed at 1). Throws vp::Error
// on fewer than 3 pairs, columns that differ in count, or points that are all on one line.
RigidTransform fit_rigid(const Eigen::Matrix3Xd& from, const Eigen::Matrix3Xd& to);

struct RigidRansacSettings {
  double inlier_distance = 0.01;  // world units: a pair this close under the transform agrees
  double confidence = 0.999;      // that one sample of inliers is drawn, for the adaptive count
  int max_iterations = 10'000;
  int min_inliers = 3;
  double min_sine = 0.05;  // a sample's triangle has an angle whose sine is below this: collinear, redrawn
  std::uint64_t seed = 1;
};

struct RigidFit {
  RigidTransform transform;
  std::vector<int> inliers;  // indices of the pairs that agree with `transform`, ascending
  double rms = 0;            // of the inliers' residuals
  int iterations = 0;        // samples drawn (collinear ones included)
  int rejected = 0;          // of them, collinear
};

// Throws vp::Error when fewer than max(3, min_inliers) pairs agree with any sample, or every sample
// drawn is collinear.
RigidFit rigid_ransac(const Eigen::Matrix3Xd& from, const Eigen::Matrix3Xd& to, const RigidRansacSettings& settings);

// The paper's Maximum Surface Distance, eq. (1): the largest distance between a model point placed
// by the ground truth and by the estimate.
double max_surface_distance(const RigidTransform& truth, const RigidTransform& estimate, const Eigen::Matrix3Xd& model);

// The 50th, 75th and 90th percentiles the paper reports (linear between order statistics). Throws
// on an empty list.
struct MsdPercentiles {
  double p50 = 0, p75 = 0, p90 = 0;
};
MsdPercentiles msd_percentiles(std::vector<double> errors);

}  // namespace vp::geom
