#pragma once
// vp.PointPairs: 3D–3D correspondences, points of an object's model frame and where they were seen
// in the world (paper 001's equipment and world coordinates). vp.RigidPose: the rigid transform
// from the model frame to the world, X_world = R·X_model + t, and how well the pairs agree with it.
// Provided by the `geom` plugin.
#include <opencv2/core.hpp>
#include <string>
#include <vector>
#include <vp/payload.hpp>

namespace vp {

struct PointPairs {
  std::string source;  // the file they were read from, or the stage that made them
  std::vector<cv::Vec3d> model, world;
};

struct RigidPose {
  cv::Matx33d R = cv::Matx33d::eye();
  cv::Vec3d t;
  int pairs = 0, inliers = 0;
  double rms = 0;  // of the inliers' residuals, world units
  int iterations = 0;
};

inline void to_json(const PointPairs& p, JsonWriter& out) {
  out.begin_object();
  out.field("source", p.source);
  out.field("pairs", static_cast<std::int64_t>(p.model.size()));
  out.end_object();
}

inline void to_json(const RigidPose& p, JsonWriter& out) {
  out.begin_object();
  out.key("R");
  out.begin_array();
  for (int i = 0; i < 9; ++i) out.value(p.R.val[i]);
  out.end_array();
  out.key("t");
  out.begin_array();
  for (int i = 0; i < 3; ++i) out.value(p.t[i]);
  out.end_array();
  out.field("pairs", p.pairs);
  out.field("inliers", p.inliers);
  out.field("rms", p.rms);
  out.field("iterations", p.iterations);
  out.end_object();
}

}  // namespace vp

VP_PAYLOAD_TYPE(vp::PointPairs, "vp.PointPairs", "3D-3D correspondences: model-frame points and their world positions");
VP_PAYLOAD_TYPE(vp::RigidPose, "vp.RigidPose",
                "A rigid transform from a model frame to the world (R, t), with the pairs that agree with it");
