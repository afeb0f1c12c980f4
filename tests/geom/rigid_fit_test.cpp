// Umeyama without scale and RANSAC about it against transforms the test makes, with outliers and
// degenerate samples; the MSD metric and its percentiles.
#include <gtest/gtest.h>

#include <unistd.h>
#include <Eigen/Geometry>
#include <random>

#include <filesystem>
#include <fstream>
#include <point_pairs_file.hpp>
#include <rigid_fit.hpp>
#include <vp/error.hpp>

namespace vp::geom {
namespace {

RigidTransform known_transform() {
  RigidTransform T;
  T.R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  T.t = {0.3, -1.2, 2.5};
  return T;
}

double angle_degrees(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() * 180 / M_PI;
}

Eigen::Matrix3Xd random_points(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Matrix3Xd p(3, n);
  for (int i = 0; i < n; ++i) p.col(i) = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return p;
}

TEST(RigidFit, UmeyamaRecoversAnExactTransform) {
  std::mt19937 rng(3);
  const Eigen::Matrix3Xd from = random_points(10, rng);
  const RigidTransform T = known_transform();
  const Eigen::Matrix3Xd to = (T.R * from).colwise() + T.t;
  const RigidTransform fit = fit_rigid(from, to);
  EXPECT_LT(angle_degrees(fit.R, T.R), 1e-6);
  EXPECT_LT((fit.t - T.t).norm(), 1e-9);
  EXPECT_NEAR(fit.R.determinant(), 1.0, 1e-12);
}

TEST(RigidFit, AMirrorImageIsFittedByARotation) {
  std::mt19937 rng(4);
  const Eigen::Matrix3Xd from = random_points(20, rng);
  Eigen::Matrix3Xd to = from;
  to.row(0) *= -1;  // a reflection: no rotation maps one onto the other
  EXPECT_NEAR(fit_rigid(from, to).R.determinant(), 1.0, 1e-9);
}

TEST(RigidFit, TooFewOrCollinearPointsAreErrors) {
  Eigen::Matrix3Xd line(3, 4);
  line << 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3;
  EXPECT_THROW(fit_rigid(line, line), Error);
  EXPECT_THROW(fit_rigid(line.leftCols(2), line.leftCols(2)), Error);
  EXPECT_THROW(fit_rigid(line, line.leftCols(3)), Error);
}

// Half the pairs are the transform's (with 2 mm of noise), half are random points.
TEST(RigidFit, RansacRecoversAKnownTransformWithHalfOutliers) {
  std::mt19937 rng(5);
  const int n = 200;
  const Eigen::Matrix3Xd from = random_points(n, rng);
  const RigidTransform T = known_transform();
  Eigen::Matrix3Xd to = (T.R * from).colwise() + T.t;
  std::normal_distribution<double> noise(0, 0.002);
  const Eigen::Matrix3Xd outliers = random_points(n, rng) * 3;
  for (int i = 0; i < n; ++i) {
    if (i % 2) {
      to.col(i) = outliers.col(i);
    } else {
      to.col(i) += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    }
  }
  RigidRansacSettings s;
  s.inlier_distance = 0.01;
  const RigidFit fit = rigid_ransac(from, to, s);
  EXPECT_LT(angle_degrees(fit.transform.R, T.R), 0.5);
  EXPECT_LT((fit.transform.t - T.t).norm(), 0.005);
  EXPECT_GE(fit.inliers.size(), 95U);
  EXPECT_LE(fit.inliers.size(), 110U);  // the true ones, and the odd random point that lands near its pair
  EXPECT_LT(fit.rms, 0.006);
  // At 50 % inliers, 99.9 % confidence needs about 52 samples: far fewer than the cap.
  EXPECT_LT(fit.iterations, 200);
}

TEST(RigidFit, RansacRedrawsCollinearSamples) {
  std::mt19937 rng(6);
  // Most points on one line (from which no triple fixes the rotation), a few off it.
  Eigen::Matrix3Xd from(3, 40);
  for (int i = 0; i < 34; ++i) from.col(i) = Eigen::Vector3d(i * 0.05, 0, 0);
  from.rightCols(6) = random_points(6, rng);
  const RigidTransform T = known_transform();
  const Eigen::Matrix3Xd to = (T.R * from).colwise() + T.t;
  const RigidFit fit = rigid_ransac(from, to, {});
  EXPECT_GT(fit.rejected, 0);
  EXPECT_LT(angle_degrees(fit.transform.R, T.R), 1e-4);
  EXPECT_EQ(fit.inliers.size(), 40U);
}

TEST(RigidFit, NoAgreementIsAnError) {
  std::mt19937 rng(7);
  const Eigen::Matrix3Xd from = random_points(30, rng), to = random_points(30, rng);
  RigidRansacSettings s;
  s.min_inliers = 10;
  s.max_iterations = 500;
  EXPECT_THROW(rigid_ransac(from, to, s), Error);
}

TEST(RigidFit, MaxSurfaceDistanceAndItsPercentiles) {
  RigidTransform quarter;
  quarter.R = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Matrix3Xd model(3, 2);
  model << 1, 0.5, 0, 0, 0, 0;  // (1,0,0) moves √2 under the quarter turn, (0.5,0,0) half that
  EXPECT_NEAR(max_surface_distance(RigidTransform{}, quarter, model), std::sqrt(2.0), 1e-12);
  const MsdPercentiles p = msd_percentiles({11, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  EXPECT_DOUBLE_EQ(p.p50, 6);
  EXPECT_DOUBLE_EQ(p.p75, 8.5);
  EXPECT_DOUBLE_EQ(p.p90, 10);
  EXPECT_THROW(msd_percentiles({}), Error);
}

std::string error_of_missing(const std::filesystem::path& file) {
  try {
    read_point_pairs(file);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(PointPairsFile, PairsAreReadAndBadLinesNamed) {
  const auto file = std::filesystem::temp_directory_path() / ("vp_pairs_" + std::to_string(::getpid()) + ".txt");
  auto read = [&](const std::string& text) {
    std::ofstream(file) << text;
    return read_point_pairs(file);
  };
  auto error = [&](const std::string& text) {
    try {
      read(text);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const PointPairs p = read("# model, then world\n0 0 0 1 2 3\n\n1, 0, 0, 2, 2, 3\n");
  ASSERT_EQ(p.model.size(), 2U);
  EXPECT_EQ(p.model[1][0], 1);
  EXPECT_EQ(p.world[1][0], 2);
  EXPECT_EQ(p.world[0][2], 3);
  EXPECT_NE(error("0 0 0 1 2\n").find(":1: a pair is six numbers"), std::string::npos);
  EXPECT_NE(error("0 0 0 1 2 3\n0 0 0 1 2 3 4\n").find(":2: a pair is six numbers"), std::string::npos);
  EXPECT_NE(error("# nothing\n").find("holds no point pair"), std::string::npos);
  std::filesystem::remove(file);
  EXPECT_NE(error_of_missing(file).find("does not exist"), std::string::npos);
}

}  // namespace
}  // namespace vp::geom
