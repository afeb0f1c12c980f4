#pragma once
// vp.Homography: a planar perspective map from one image's pixel coordinates onto another's —
// a reference onto a query (feature matching), or a query's contour onto a template's (the
// quadrant corners of paper 000, Fig. 4). Provided by the `geom` plugin.
#include <opencv2/core.hpp>
#include <string>
#include <vp/payload.hpp>

namespace vp {

struct Homography {
  cv::Matx33d H = cv::Matx33d::eye();  // (x', y', w')ᵀ = H (x, y, 1)ᵀ: `from` pixels onto `to` pixels
  cv::Size from_size, to_size;         // the images (or contours' images) it maps between
  std::string method;                  // how H was found, e.g. "akaze+magsac", "quadrant corners"
  int matches = 0;                     // correspondences it was estimated from
  int inliers = 0;                     // of those, the ones it maps within the estimator's threshold
  std::string fallback;                // why the method's own H was not used (a fallback's is), or ""
};

// A point through H (no check that it stays in front of the camera).
inline cv::Point2d apply(const Homography& h, cv::Point2d p) {
  const cv::Vec3d q = h.H * cv::Vec3d(p.x, p.y, 1);
  return {q[0] / q[2], q[1] / q[2]};
}

inline void to_json(const Homography& h, JsonWriter& out) {
  out.begin_object();
  out.key("H");
  out.begin_array();
  for (int i = 0; i < 9; ++i) out.value(h.H.val[i]);
  out.end_array();
  out.field("method", h.method);
  out.field("matches", h.matches);
  out.field("inliers", h.inliers);
  if (!h.fallback.empty()) out.field("fallback", h.fallback);
  out.field("from_width", h.from_size.width);
  out.field("from_height", h.from_size.height);
  out.field("to_width", h.to_size.width);
  out.field("to_height", h.to_size.height);
  out.end_object();
}

}  // namespace vp

VP_PAYLOAD_TYPE(vp::Homography, "vp.Homography",
                "A 3x3 homography (row-major H) from one image's pixels onto another's, with how it was found: method, "
                "matches, inliers, and the reason for a fallback");
