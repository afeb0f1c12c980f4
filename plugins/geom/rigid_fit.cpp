#include "rigid_fit.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vp/error.hpp>

namespace vp::geom {

namespace {

// The smallest sine of the triangle's angles, from its area over its sides: 0 when it is a line.
double smallest_sine(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double twice_area = (b - a).cross(c - a).norm();
  const double ab = (b - a).norm(), bc = (c - b).norm(), ca = (a - c).norm();
  const double longest = std::max({ab * ca, ab * bc, bc * ca});  // the two sides about the smallest angle
  return longest > 0 ? twice_area / longest : 0.0;
}

Eigen::Matrix3Xd columns(const Eigen::Matrix3Xd& m, const std::vector<int>& idx) {
  Eigen::Matrix3Xd out(3, static_cast<Eigen::Index>(idx.size()));
  for (std::size_t i = 0; i < idx.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = m.col(idx[i]);
  return out;
}

std::vector<int> agreeing(const RigidTransform& T, const Eigen::Matrix3Xd& from, const Eigen::Matrix3Xd& to,
                          double distance) {
  std::vector<int> out;
  const double d2 = distance * distance;
  for (Eigen::Index i = 0; i < from.cols(); ++i) {
    if ((T(from.col(i)) - to.col(i)).squaredNorm() <= d2) out.push_back(static_cast<int>(i));
  }
  return out;
}

}  // namespace

RigidTransform fit_rigid(const Eigen::Matrix3Xd& from, const Eigen::Matrix3Xd& to) {
  if (from.cols() != to.cols()) {
    throw Error("a rigid fit needs as many target points as source points; got " + std::to_string(from.cols()) +
                " and " + std::to_string(to.cols()));
  }
  if (from.cols() < 3) throw Error("a rigid fit needs at least 3 point pairs; got " + std::to_string(from.cols()));
  // Collinear points leave the rotation about their line free: Umeyama would return one of many.
  const Eigen::Matrix3Xd centred = from.colwise() - from.rowwise().mean();
  const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(centred);
  const Eigen::Vector3d s = svd.singularValues();
  if (s[0] <= 0 || s[1] <= 1e-9 * s[0]) throw Error("a rigid fit's source points are all on one line");
  const Eigen::Matrix4d T = Eigen::umeyama(from, to, false);
  RigidTransform out;
  out.R = T.topLeftCorner<3, 3>();
  out.t = T.topRightCorner<3, 1>();
  return out;
}

RigidFit rigid_ransac(const Eigen::Matrix3Xd& from, const Eigen::Matrix3Xd& to, const RigidRansacSettings& s) {
  if (from.cols() != to.cols()) {
    throw Error("RANSAC needs as many target points as source points; got " + std::to_string(from.cols()) + " and " +
                std::to_string(to.cols()));
  }
  const int n = static_cast<int>(from.cols());
  const int needed = std::max(3, s.min_inliers);
  if (n < needed) {
    throw Error("RANSAC needs at least " + std::to_string(needed) + " point pairs; got " + std::to_string(n));
  }
  std::mt19937_64 rng(s.seed);
  std::uniform_int_distribution<int> pick(0, n - 1);
  RigidFit best;
  double wanted = s.max_iterations;
  while (best.iterations < std::min<double>(wanted, s.max_iterations)) {
    ++best.iterations;
    int a = pick(rng), b = pick(rng), c = pick(rng);
    if (a == b || b == c || a == c) {
      ++best.rejected;
      continue;
    }
    const std::vector<int> sample{a, b, c};
    if (smallest_sine(from.col(a), from.col(b), from.col(c)) < s.min_sine ||
        smallest_sine(to.col(a), to.col(b), to.col(c)) < s.min_sine) {
      ++best.rejected;
      continue;
    }
    RigidTransform T;
    try {
      T = fit_rigid(columns(from, sample), columns(to, sample));
    } catch (const Error&) {  // collinear after all (min_sine 0 lets exact lines through): redrawn
      ++best.rejected;
      continue;
    }
    std::vector<int> inliers = agreeing(T, from, to, s.inlier_distance);
    if (inliers.size() <= best.inliers.size()) continue;
    best.transform = T;
    best.inliers = std::move(inliers);
    // Samples needed to draw one all-inlier triple with the given confidence at this inlier ratio.
    const double w = static_cast<double>(best.inliers.size()) / n;
    const double miss = 1 - w * w * w;
    wanted = miss <= 0 ? 0 : std::ceil(std::log(1 - s.confidence) / std::log(miss));
  }
  if (static_cast<int>(best.inliers.size()) < needed) {
    throw Error("RANSAC found no rigid transform that " + std::to_string(needed) + " of the " + std::to_string(n) +
                " point pairs agree with (within " + std::to_string(s.inlier_distance) + "; " +
                std::to_string(best.rejected) + " of " + std::to_string(best.iterations) +
                " samples were collinear or repeated)");
  }
  // Refit on the inliers until they stop changing (a few rounds at most).
  for (int round = 0; round < 5; ++round) {
    const RigidTransform T = fit_rigid(columns(from, best.inliers), columns(to, best.inliers));
    std::vector<int> inliers = agreeing(T, from, to, s.inlier_distance);
    if (static_cast<int>(inliers.size()) < needed) break;
    const bool same = inliers == best.inliers;
    best.transform = T;
    best.inliers = std::move(inliers);
    if (same) break;
  }
  double sum = 0;
  for (int i : best.inliers) sum += (best.transform(from.col(i)) - to.col(i)).squaredNorm();
  best.rms = std::sqrt(sum / static_cast<double>(best.inliers.size()));
  return best;
}

double max_surface_distance(const RigidTransform& truth, const RigidTransform& estimate,
                            const Eigen::Matrix3Xd& model) {
  if (model.cols() == 0) throw Error("the MSD needs at least one model point");
  double worst = 0;
  for (Eigen::Index i = 0; i < model.cols(); ++i) {
    worst = std::max(worst, (truth(model.col(i)) - estimate(model.col(i))).norm());
  }
  return worst;
}

MsdPercentiles msd_percentiles(std::vector<double> errors) {
  if (errors.empty()) throw Error("MSD percentiles of no errors");
  std::sort(errors.begin(), errors.end());
  auto at = [&](double q) {
    const double pos = q * static_cast<double>(errors.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, errors.size() - 1);
    return errors[lo] + (pos - static_cast<double>(lo)) * (errors[hi] - errors[lo]);
  };
  return {at(0.50), at(0.75), at(0.90)};
}

}  // namespace vp::geom
