#pragma once
// A pinhole camera in OpenCV's convention: x right, y down, z forward; R, t map model coordinates
// to camera coordinates (X_c = R X + t), K maps camera coordinates to pixels.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace vp::render {

struct Camera {
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  int width = 0, height = 0;

  Eigen::Vector3d centre() const { return -R.transpose() * t; }  // in model coordinates
};

// A viewpoint on a sphere about the model's centre, in degrees: θ the azimuth about the model's
// z axis, φ the elevation above its xy-plane, ψ the roll about the viewing direction (paper 000,
// Fig. 6).
struct Viewpoint {
  double theta = 0, phi = 0, psi = 0;
};

// Which of the model's axes is up: z (CAD, most scanned parts) or y (ShapeNet, most OBJ exports).
enum class UpAxis { z, y };

// The camera at `viewpoint`, `distance` from `centre`, looking at it: z′ towards the centre, x′
// perpendicular to the plane of the model's up axis and z′ (so the model's up stays up in the
// image before the roll), then rolled by ψ. With up = y, θ turns about y and φ rises towards it
// (the z-up frame's x, y, z are the model's z, x, y).
Camera look_at(const Eigen::Vector3d& centre, const Viewpoint& viewpoint, double distance, double focal_px, int width,
               int height, UpAxis up = UpAxis::z);

// "θ,φ,ψ; θ,φ,ψ; ..." (degrees; ψ may be left out) as viewpoints; throws vp::Error naming the
// entry that is not three numbers.
std::vector<Viewpoint> parse_viewpoints(const std::string& text);

}  // namespace vp::render
