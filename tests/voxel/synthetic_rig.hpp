#pragma once
// A synthetic rig for the voxel tests: cameras on a ring (and two above) looking at the origin,
// and the exact silhouettes of a sphere in them (a pixel is inside when its ray meets the sphere).
#include <cmath>
#include <opencv2/core.hpp>
#include <ostream>
#include <string>
#include <vector>
#include <vp/vision/cameras.hpp>

namespace vp::test {

// A camera at `centre` looking at `target`, image `size`, focal `f` pixels, principal point at the
// image's centre; OpenCV's frame (x right, y down, z forward), up roughly world +z.
inline Camera looking_at(const std::string& name, const cv::Vec3d& centre, const cv::Vec3d& target, cv::Size size,
                         double f) {
  const cv::Vec3d z = cv::normalize(target - centre);
  cv::Vec3d up(0, 0, 1);
  if (std::abs(z.dot(up)) > 0.99) up = {0, 1, 0};
  const cv::Vec3d x = cv::normalize(z.cross(up));  // right
  const cv::Vec3d y = z.cross(x);                  // down
  Camera c;
  c.view = name;
  c.R = cv::Matx33d(x[0], x[1], x[2], y[0], y[1], y[2], z[0], z[1], z[2]);
  c.t = -(c.R * centre);
  c.K = cv::Matx33d(f, 0, (size.width - 1) / 2.0, 0, f, (size.height - 1) / 2.0, 0, 0, 1);
  return c;
}

// `n` cameras on a ring of `radius` about the origin at height `height`, plus `above` looking down.
inline std::vector<Camera> ring(int n, double radius, double height, cv::Size size, double f, int above = 0) {
  std::vector<Camera> out;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    out.push_back(looking_at("cam" + std::to_string(i), {radius * std::cos(a), radius * std::sin(a), height}, {0, 0, 0},
                             size, f));
  }
  for (int i = 0; i < above; ++i) {
    const double a = 2 * M_PI * (i + 0.5) / above;
    out.push_back(looking_at("top" + std::to_string(i),
                             {0.4 * radius * std::cos(a), 0.4 * radius * std::sin(a), radius}, {0, 0, 0}, size, f));
  }
  return out;
}

// The silhouette (CV_8U, 255 inside) of a sphere of `r` at `c` in `camera`'s image of `size`.
inline cv::Mat sphere_silhouette(const Camera& camera, cv::Size size, const cv::Vec3d& c, double r) {
  cv::Mat out(size, CV_8U, cv::Scalar(0));
  const cv::Matx33d Kinv = camera.K.inv();
  const cv::Vec3d o = camera.centre();
  for (int v = 0; v < size.height; ++v)
    for (int u = 0; u < size.width; ++u) {
      const cv::Vec3d d = cv::normalize(camera.R.t() * (Kinv * cv::Vec3d(u, v, 1)));
      const cv::Vec3d oc = c - o;
      const double along = oc.dot(d);
      if (along > 0 && oc.dot(oc) - along * along <= r * r) out.at<uchar>(v, u) = 255;
    }
  return out;
}

// The cameras as io.Cameras' YAML format.
inline void write_cameras_yaml(std::ostream& out, const std::vector<Camera>& cameras) {
  out << "cameras:\n";
  for (const Camera& c : cameras) {
    out << "  - {view: " << c.view << ", K: [";
    for (int k = 0; k < 9; ++k) out << (k ? ", " : "") << c.K.val[k];
    out << "], R: [";
    for (int k = 0; k < 9; ++k) out << (k ? ", " : "") << c.R.val[k];
    out << "], t: [" << c.t[0] << ", " << c.t[1] << ", " << c.t[2] << "]}\n";
  }
}

}  // namespace vp::test
