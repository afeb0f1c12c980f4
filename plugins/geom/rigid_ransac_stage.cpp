// Example config:
//   - id: pose
//     type: geom.RigidRansac
//     in: {pairs: pairs.pairs}
//     params: {inlier_distance: 0.01, confidence: 0.999}
//
// The rigid transform from a model frame to the world from 3D–3D correspondences with outliers
// (paper 001's coarse pose, Horn's problem solved by Umeyama's method inside RANSAC; rigid_fit.hpp).
#include "rigid_fit.hpp"
#include "stages.hpp"

namespace vp::geom {

namespace {

class RigidRansac final : public Stage {
 public:
  struct Settings {
    double inlier_distance = 0.01, confidence = 0.999, min_sine = 0.05;
    int max_iterations = 10'000, min_inliers = 3, seed = 1;
  };

  static void declare(Contract& c) {
    c.doc(
        "The rigid transform (rotation and translation, no scale) that maps model points onto their world "
        "positions: Umeyama's least squares on samples of three pairs in RANSAC (near-collinear samples redrawn, the "
        "iteration count adapted to the inlier ratio), refitted on the inliers.");
    c.input<PointPairs>("pairs", "Model points and their world positions (geom.PointPairsFile, or a feature stage)");
    c.output<RigidPose>("pose", "R, t (model to world), pairs, inliers, rms, iterations");
    c.param("inlier_distance", &Settings::inlier_distance, 0.01,
            "A pair this close (world units) under the transform agrees with it")
        .range(1e-12, 1e12);
    c.param("confidence", &Settings::confidence, 0.999, "That an all-inlier sample is drawn, for the adaptive count")
        .range(0.5, 0.999999);
    c.param("max_iterations", &Settings::max_iterations, 10'000, "Samples drawn at most").range(1, 10'000'000);
    c.param("min_inliers", &Settings::min_inliers, 3, "Pairs that must agree, else the item fails").range(3, 1 << 30);
    c.param("min_sine", &Settings::min_sine, 0.05,
            "A sample whose triangle has an angle with a smaller sine is collinear, and redrawn")
        .range(0.0, 1.0);
    c.param("seed", &Settings::seed, 1, "The sampler's seed (runs are repeatable)").range(0, 1 << 30);
  }

  void open(const Params& p) override {
    const Settings s = p.settings<Settings>();
    rs_ = {s.inlier_distance, s.confidence, s.max_iterations,
           s.min_inliers,     s.min_sine,   static_cast<std::uint64_t>(s.seed)};
  }

  void process(Context& ctx) override {
    const auto& pairs = ctx.in<PointPairs>("pairs");
    if (pairs.model.size() != pairs.world.size()) {
      throw Error("geom.RigidRansac: " + pairs.source + " has " + std::to_string(pairs.model.size()) +
                  " model points but " + std::to_string(pairs.world.size()) + " world points");
    }
    const auto n = static_cast<Eigen::Index>(pairs.model.size());
    Eigen::Matrix3Xd model(3, n), world(3, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) {
        model(k, i) = pairs.model[static_cast<std::size_t>(i)][k];
        world(k, i) = pairs.world[static_cast<std::size_t>(i)][k];
      }
    }
    RigidFit fit;
    try {
      fit = rigid_ransac(model, world, rs_);
    } catch (const Error& e) {
      throw Error("geom.RigidRansac: " + pairs.source + ": " + e.what());
    }
    RigidPose pose;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) pose.R(r, c) = fit.transform.R(r, c);
      pose.t[r] = fit.transform.t[r];
    }
    pose.pairs = static_cast<int>(n);
    pose.inliers = static_cast<int>(fit.inliers.size());
    pose.rms = fit.rms;
    pose.iterations = fit.iterations;
    ctx.out("pose", pose);
  }

 private:
  RigidRansacSettings rs_;
};

}  // namespace

void register_rigid_ransac(Registrar& r) { r.stage<RigidRansac>("geom.RigidRansac"); }

}  // namespace vp::geom
