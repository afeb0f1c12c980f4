#pragma once
// vp.Cameras: the calibrated cameras of a multi-view rig, one per view, as io.Cameras reads them.
// A world point X is seen at pixel K·(R·X + t) (OpenCV's camera frame: x right, y down, z forward;
// pixel centres at integer coordinates, the image's origin at its top-left corner).
#include <opencv2/core.hpp>
#include <string>
#include <string_view>
#include <vector>
#include <vp/payload.hpp>

namespace vp {

struct Camera {
  std::string view;  // the view's name: its image file's stem ("dinoSR0001")
  cv::Matx33d K = cv::Matx33d::eye();
  cv::Matx33d R = cv::Matx33d::eye();  // world to camera
  cv::Vec3d t;

  // K·[R | t], world points to homogeneous pixels.
  [[nodiscard]] cv::Matx34d projection() const {
    const cv::Matx33d KR = K * R;
    const cv::Vec3d Kt = K * t;
    return {KR(0, 0), KR(0, 1), KR(0, 2), Kt[0],    KR(1, 0), KR(1, 1),
            KR(1, 2), Kt[1],    KR(2, 0), KR(2, 1), KR(2, 2), Kt[2]};
  }
  // The camera's centre in world coordinates, −Rᵀ·t.
  [[nodiscard]] cv::Vec3d centre() const { return -(R.t() * t); }
  // The viewing direction (the camera's z axis) in world coordinates.
  [[nodiscard]] cv::Vec3d axis() const { return {R(2, 0), R(2, 1), R(2, 2)}; }
};

struct Cameras {
  std::string source;  // the file they were read from
  std::vector<Camera> cameras;

  // The camera of `view`, or null.
  [[nodiscard]] const Camera* find(std::string_view view) const {
    for (const Camera& c : cameras) {
      if (c.view == view) return &c;
    }
    return nullptr;
  }
};

inline void to_json(const Cameras& set, JsonWriter& out) {
  out.begin_object();
  out.field("source", set.source);
  out.field("cameras", static_cast<std::int64_t>(set.cameras.size()));
  out.key("views");
  out.begin_array();
  for (const Camera& c : set.cameras) out.value(c.view);
  out.end_array();
  out.end_object();
}

}  // namespace vp

VP_PAYLOAD_TYPE(vp::Cameras, "vp.Cameras",
                "Calibrated cameras, one per view: intrinsics K and the world-to-camera pose R, t");
