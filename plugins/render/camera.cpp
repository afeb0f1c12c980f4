#include "camera.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <vp/error.hpp>

namespace vp::render {

namespace {

double radians(double degrees) { return degrees * M_PI / 180.0; }

}  // namespace

Camera look_at(const Eigen::Vector3d& centre, const Viewpoint& v, double distance, double focal_px, int width,
               int height, UpAxis up) {
  const double theta = radians(v.theta), phi = radians(v.phi);
  const Eigen::Vector3d direction(std::cos(phi) * std::cos(theta), std::cos(phi) * std::sin(theta), std::sin(phi));
  const Eigen::Vector3d z = -direction;
  // Perpendicular to the plane of the model's z axis and z′; defined by θ alone, so also at the poles.
  const Eigen::Vector3d x(-std::sin(theta), std::cos(theta), 0);
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R;
  R.row(0) = x;
  R.row(1) = y;
  R.row(2) = z;
  R = Eigen::AngleAxisd(radians(v.psi), Eigen::Vector3d::UnitZ()).toRotationMatrix() * R;

  // The z-up frame in the model's: a cyclic permutation (a rotation) when the model's up is y.
  Eigen::Matrix3d to_model = Eigen::Matrix3d::Identity();
  if (up == UpAxis::y) to_model << 0, 1, 0, 0, 0, 1, 1, 0, 0;
  Camera c;
  c.R = R * to_model.transpose();
  c.t = -c.R * (centre + distance * (to_model * direction));
  c.width = width;
  c.height = height;
  c.K << focal_px, 0, width / 2.0, 0, focal_px, height / 2.0, 0, 0, 1;
  return c;
}

std::vector<Viewpoint> parse_viewpoints(const std::string& text) {
  std::vector<Viewpoint> out;
  std::stringstream entries(text);
  for (std::string entry; std::getline(entries, entry, ';');) {
    if (entry.find_first_not_of(" \t") == std::string::npos) continue;
    std::stringstream fields(entry);
    std::vector<double> numbers;
    for (std::string field; std::getline(fields, field, ',');) {
      std::size_t used = 0;
      double value = 0;
      try {
        value = std::stod(field, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || field.find_first_not_of(" \t", used) != std::string::npos) {
        throw Error("viewpoint '" + entry + "': '" + field + "' is not a number");
      }
      numbers.push_back(value);
    }
    if (numbers.size() < 2 || numbers.size() > 3) {
      throw Error("viewpoint '" + entry + "' must be θ,φ or θ,φ,ψ in degrees");
    }
    out.push_back({numbers[0], numbers[1], numbers.size() == 3 ? numbers[2] : 0.0});
  }
  if (out.empty()) throw Error("no viewpoint in '" + text + "' (write θ,φ,ψ; θ,φ,ψ in degrees)");
  return out;
}

}  // namespace vp::render
