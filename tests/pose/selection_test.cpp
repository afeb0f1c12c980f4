// Pose selection (paper 000, Algorithm 1): geodesic and chordal angles between rotations, the
// FLANN rotation index against a brute-force search, and candidate + voting selection — across
// the θ = 0/360° seam and at the pole, and against a lone low-cost spike.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>
#include <vp/error.hpp>

#include "camera.hpp"
#include "pose_selection.hpp"
#include "rotation_index.hpp"

namespace vp::pose {
namespace {

constexpr double kPi = 3.14159265358979323846;

Rotation rz(double degrees) {
  return Eigen::AngleAxisd(degrees * kPi / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

std::vector<Rotation> random_rotations(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Rotation> out;
  for (int i = 0; i < n; ++i) {
    // A normalised 4-D Gaussian is a uniformly random unit quaternion.
    out.push_back(Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix());
  }
  return out;
}

// Indices of `rotations` by geodesic angle to `r`, nearest first (brute force).
std::vector<int> brute_nearest(const std::vector<Rotation>& rotations, const Rotation& r) {
  std::vector<int> order(rotations.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return geodesic_degrees(r, rotations[static_cast<std::size_t>(a)]) <
           geodesic_degrees(r, rotations[static_cast<std::size_t>(b)]);
  });
  return order;
}

// Poses on a look-at grid: θ every 2° from 1° (so 359° and 1° straddle the seam), φ 30..90 every
// 10°, ψ every 45°.
struct Grid {
  std::vector<render::Viewpoint> views;
  std::vector<Rotation> rotations;

  Grid() {
    for (int theta = 1; theta < 360; theta += 2) {
      for (int phi = 30; phi <= 90; phi += 10) {
        for (int psi = 0; psi < 360; psi += 45) add({double(theta), double(phi), double(psi)});
      }
    }
  }
  void add(const render::Viewpoint& v) {
    views.push_back(v);
    rotations.push_back(render::look_at(Eigen::Vector3d::Zero(), v, 5, 100, 64, 64).R);
  }
  [[nodiscard]] int find(double theta, double phi, double psi) const {
    for (std::size_t i = 0; i < views.size(); ++i) {
      if (views[i].theta == theta && views[i].phi == phi && views[i].psi == psi) return static_cast<int>(i);
    }
    return -1;
  }
  [[nodiscard]] int size() const { return static_cast<int>(views.size()); }
};

Rotation pose_rotation(double theta, double phi, double psi) {
  return render::look_at(Eigen::Vector3d::Zero(), {theta, phi, psi}, 5, 100, 64, 64).R;
}

// Cost: the geodesic angle to `truth` plus seeded noise of up to 2°.
std::vector<double> noisy_distance_costs(const Grid& grid, const Rotation& truth, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(0, 2);
  std::vector<double> costs;
  for (const Rotation& r : grid.rotations) costs.push_back(geodesic_degrees(r, truth) + noise(rng));
  return costs;
}

double raw_theta_gap(double a, double b) { return std::abs(a - b); }  // what a naive (θ, φ, ψ) metric sees

// The geodesic angle of Rz(a) from the identity is a, symmetric in its arguments, 180 at a half turn.
TEST(Geodesic, AngleOfAZRotation) {
  for (double a : {0.0, 0.5, 10.0, 45.0, 90.0, 135.0, 179.0}) {
    EXPECT_NEAR(geodesic_degrees(rz(a), Rotation::Identity()), a, 1e-6) << a;
    EXPECT_NEAR(geodesic_degrees(Rotation::Identity(), rz(-a)), a, 1e-6) << a;
  }
  EXPECT_NEAR(geodesic_degrees(rz(180), Rotation::Identity()), 180, 1e-6);
  const std::vector<Rotation> r = random_rotations(20, 7);
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    EXPECT_NEAR(geodesic_degrees(r[i], r[i + 1]), geodesic_degrees(r[i + 1], r[i]), 1e-9);
    // Left-invariant: turning both rotations alike keeps their angle.
    EXPECT_NEAR(geodesic_degrees(r[0] * r[i], r[0] * r[i + 1]), geodesic_degrees(r[i], r[i + 1]), 1e-6);
  }
}

// chordal_to_degrees inverts ‖R1 − R2‖_F = 2√2 sin(angle/2), the premise of the 9-D Euclidean search.
TEST(Geodesic, ChordalToDegreesInvertsTheChord) {
  for (double a : {0.0, 1.0, 30.0, 90.0, 150.0, 180.0}) {
    EXPECT_NEAR(chordal_to_degrees(2 * std::sqrt(2.0) * std::sin(a * kPi / 360)), a, 1e-6) << a;
  }
  const std::vector<Rotation> r = random_rotations(30, 11);
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    EXPECT_NEAR(chordal_to_degrees((r[i] - r[i + 1]).norm()), geodesic_degrees(r[i], r[i + 1]), 1e-6);
  }
}

// The index's k nearest are the brute-force geodesic nearest, nearest first, with their angles.
TEST(RotationIndex, NearestMatchesBruteForce) {
  const std::vector<Rotation> rotations = random_rotations(400, 1);
  const RotationIndex index(rotations);
  ASSERT_EQ(index.size(), 400);
  for (const Rotation& q : random_rotations(50, 2)) {
    const std::vector<Neighbour> found = index.nearest(q, 6);
    const std::vector<int> brute = brute_nearest(rotations, q);
    ASSERT_EQ(found.size(), 6u);
    EXPECT_EQ(found[0].index, brute[0]);
    for (std::size_t i = 0; i < found.size(); ++i) {
      const double truth = geodesic_degrees(q, rotations[static_cast<std::size_t>(found[i].index)]);
      EXPECT_NEAR(found[i].degrees, truth, 0.05);  // the index holds floats
      EXPECT_NEAR(truth, geodesic_degrees(q, rotations[static_cast<std::size_t>(brute[i])]), 1e-3);
      if (i > 0) {
        EXPECT_GE(found[i].degrees, found[i - 1].degrees);
      }
    }
  }
  // A member finds itself first, at (nearly) zero.
  EXPECT_EQ(index.nearest(rotations[17], 1)[0].index, 17);
  EXPECT_NEAR(index.nearest(rotations[17], 1)[0].degrees, 0, 0.05);
}

// Asking for more neighbours than there are returns them all, each once; an empty index throws.
TEST(RotationIndex, KLargerThanTheSizeReturnsAll) {
  const std::vector<Rotation> rotations = random_rotations(10, 3);
  const RotationIndex index(rotations);
  const std::vector<Neighbour> all = index.nearest(Rotation::Identity(), 25);
  ASSERT_EQ(all.size(), 10u);
  std::vector<int> seen;
  for (const Neighbour& n : all) seen.push_back(n.index);
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(std::unique(seen.begin(), seen.end()), seen.end());
  EXPECT_TRUE(index.nearest(Rotation::Identity(), 0).empty());
  EXPECT_THROW(RotationIndex(std::vector<Rotation>{}), vp::Error);
}

// Across the θ seam, the index's neighbours of θ = 359° include θ = 1° (2° apart as rotations,
// 358° apart in raw θ), and voting picks a pose next to a true pose that sits on the seam.
TEST(Selection, VotingIsRightAcrossTheThetaSeam) {
  const Grid grid;
  const RotationIndex index(grid.rotations);
  const int west = grid.find(359, 50, 0), east = grid.find(1, 50, 0);
  ASSERT_GE(west, 0);
  ASSERT_GE(east, 0);
  const std::vector<Neighbour> near_west = index.nearest(grid.rotations[static_cast<std::size_t>(west)], 5);
  const auto it = std::find_if(near_west.begin(), near_west.end(), [&](const Neighbour& n) { return n.index == east; });
  ASSERT_NE(it, near_west.end()) << "θ = 1° is not among the neighbours of θ = 359°";
  EXPECT_NEAR(it->degrees, 2, 0.1);
  EXPECT_GT(
      raw_theta_gap(grid.views[static_cast<std::size_t>(west)].theta, grid.views[static_cast<std::size_t>(east)].theta),
      300);

  const Rotation truth = pose_rotation(0, 50, 0);
  const std::vector<double> costs = noisy_distance_costs(grid, truth, 5);
  const Selection s = select_pose(costs, grid.rotations, index, {});
  ASSERT_GE(s.best(), 0);
  EXPECT_LT(geodesic_degrees(grid.rotations[static_cast<std::size_t>(s.best())], truth), 5);
  // The winner was voted on by poses from both sides of the seam.
  const double best_theta = grid.views[static_cast<std::size_t>(s.best())].theta;
  const auto& voters = s.candidates.front().voters;
  EXPECT_TRUE(std::any_of(voters.begin(), voters.end(), [&](const Neighbour& n) {
    return raw_theta_gap(grid.views[static_cast<std::size_t>(n.index)].theta, best_theta) > 180 && n.degrees < 10;
  }));
}

// At the pole (φ = 90°) every θ is the same camera: voting picks a pose near the truth, and the
// poses near it carry θ values far apart in raw terms.
TEST(Selection, VotingIsRightAtThePole) {
  const Grid grid;
  const RotationIndex index(grid.rotations);
  const Rotation truth = pose_rotation(0, 90, 0);
  const std::vector<double> costs = noisy_distance_costs(grid, truth, 6);
  const Selection s = select_pose(costs, grid.rotations, index, {});
  EXPECT_LT(geodesic_degrees(grid.rotations[static_cast<std::size_t>(s.best())], truth), 5);
  double lo = 360, hi = 0;
  for (const Candidate& c : s.candidates) {
    if (geodesic_degrees(grid.rotations[static_cast<std::size_t>(c.index)], truth) < 5) {
      lo = std::min(lo, grid.views[static_cast<std::size_t>(c.index)].theta);
      hi = std::max(hi, grid.views[static_cast<std::size_t>(c.index)].theta);
    }
  }
  EXPECT_GT(hi - lo, 90) << "the candidates near the pole should span many raw θ";
  // The same rotation reached by (θ, 90, ψ) and (θ + 90, 90, ψ − 90) is one pose to the index.
  EXPECT_NEAR(geodesic_degrees(pose_rotation(1, 90, 90), pose_rotation(91, 90, 0)), 0, 1e-9);
}

// A lone spike (lowest single cost, neighbours all high) loses to the bottom of a smooth basin
// under voting; argmin mode picks the spike.
TEST(Selection, VotingBeatsALoneSpikeAndArgminDoesNot) {
  const Grid grid;
  const RotationIndex index(grid.rotations);
  const int basin = grid.find(91, 50, 0), spike = grid.find(271, 60, 180);
  ASSERT_GE(basin, 0);
  ASSERT_GE(spike, 0);
  const Rotation& bottom = grid.rotations[static_cast<std::size_t>(basin)];
  std::vector<double> costs;
  for (const Rotation& r : grid.rotations) costs.push_back(std::min(10.0, 1.5 + 0.2 * geodesic_degrees(r, bottom)));
  // The cost is capped beyond 42.5°: the spike and all its near neighbours cost 10.
  ASSERT_GT(geodesic_degrees(grid.rotations[static_cast<std::size_t>(spike)], bottom), 60);
  costs[static_cast<std::size_t>(spike)] = 1;

  const Selection voted = select_pose(costs, grid.rotations, index, {});
  EXPECT_EQ(voted.best(), basin);
  const auto as_spike = std::find_if(voted.candidates.begin(), voted.candidates.end(),
                                     [&](const Candidate& c) { return c.index == spike; });
  ASSERT_NE(as_spike, voted.candidates.end());
  for (const Neighbour& n : as_spike->voters) EXPECT_EQ(costs[static_cast<std::size_t>(n.index)], 10);
  SelectionSettings argmin;
  argmin.mode = SelectionMode::argmin;
  const Selection plain = select_pose(costs, grid.rotations, index, argmin);
  EXPECT_EQ(plain.best(), spike);
  EXPECT_TRUE(plain.candidates.front().voters.empty());
}

// By default there are ⌈√n⌉ candidates, the lowest-cost poses, ordered by voted cost; each is
// voted on by its m nearest other poses with weights e^(−λ·degrees) as a weighted mean (Eq. 2).
TEST(Selection, CandidatesAndVotesFollowAlgorithmOne) {
  for (int n : {1, 10, 16, 17, 300}) {
    const std::vector<Rotation> rotations = random_rotations(n, 100 + static_cast<unsigned>(n));
    const RotationIndex index(rotations);
    std::vector<double> costs;
    std::mt19937 rng(static_cast<unsigned>(n));
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < n; ++i) costs.push_back(u(rng));
    const Selection s = select_pose(costs, rotations, index, {});
    const auto k = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
    ASSERT_EQ(s.candidates.size(), k) << "n = " << n;

    std::vector<double> sorted = costs;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < s.candidates.size(); ++i) {
      const Candidate& c = s.candidates[i];
      EXPECT_LE(c.cost, sorted[k - 1]) << "a candidate is not among the ⌈√n⌉ lowest";
      EXPECT_EQ(c.cost, costs[static_cast<std::size_t>(c.index)]);
      if (i > 0) {
        EXPECT_GE(c.voted, s.candidates[i - 1].voted);
      }
      // The m = 8 nearest others (fewer when there are fewer), by brute force.
      const std::vector<int> brute = brute_nearest(rotations, rotations[static_cast<std::size_t>(c.index)]);
      double sum = c.cost, weights = 1;
      std::size_t used = 0;
      for (int j : brute) {
        if (j == c.index) continue;
        if (used == 8) break;
        const double w = std::exp(-0.1 * geodesic_degrees(rotations[static_cast<std::size_t>(c.index)],
                                                          rotations[static_cast<std::size_t>(j)]));
        sum += w * costs[static_cast<std::size_t>(j)];
        weights += w;
        ++used;
      }
      EXPECT_EQ(c.voters.size(), used);
      for (const Neighbour& v : c.voters) EXPECT_NE(v.index, c.index);
      EXPECT_NEAR(c.voted, sum / weights, 1e-3) << "n = " << n;
    }
  }
  SelectionSettings three;
  three.candidates = 3;
  const std::vector<Rotation> rotations = random_rotations(50, 9);
  const RotationIndex index(rotations);
  EXPECT_EQ(select_pose(std::vector<double>(50, 1.0), rotations, index, three).candidates.size(), 3u);
}

// Costs that do not match the poses in number, or no costs, are a vp::Error.
TEST(Selection, SizeMismatchOrNoCostsThrows) {
  const std::vector<Rotation> rotations = random_rotations(10, 4);
  const RotationIndex index(rotations);
  EXPECT_THROW((void)select_pose(std::vector<double>(9, 1.0), rotations, index, {}), vp::Error);
  EXPECT_THROW((void)select_pose(std::vector<double>{}, rotations, index, {}), vp::Error);
  const std::vector<Rotation> fewer(rotations.begin(), rotations.begin() + 5);
  EXPECT_THROW((void)select_pose(std::vector<double>(10, 1.0), fewer, index, {}), vp::Error);
}

}  // namespace
}  // namespace vp::pose

namespace vp::pose {
namespace {

// The look-alike is the best candidate far from the winner (a second basin), not a neighbour.
TEST(Selection, LookAlikeIsTheBestDistantCandidate) {
  std::vector<Rotation> rotations;
  std::vector<double> costs;
  for (int a = 0; a < 360; a += 5) {
    rotations.push_back(Eigen::AngleAxisd(a * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix());
    const double from_0 = std::min(a, 360 - a), from_180 = std::abs(a - 180);
    costs.push_back(std::min(1.0 + from_0 / 10.0, 1.2 + from_180 / 10.0));  // basins at 0° and 180°
  }
  const RotationIndex index(rotations);
  SelectionSettings s;
  s.voters = 2;
  const Selection sel = select_pose(costs, rotations, index, s);
  ASSERT_EQ(sel.best(), 0);
  const Candidate* other = look_alike(sel, rotations, 45);
  ASSERT_NE(other, nullptr);
  EXPECT_EQ(other->index, 36) << "the bottom of the second basin, at 180°";
  EXPECT_EQ(look_alike(sel, rotations, 181), nullptr);
}

}  // namespace
}  // namespace vp::pose
