#include "view_sphere.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vp/error.hpp>

namespace vp::render {

namespace {

double degrees(double radians) { return radians * 180.0 / M_PI; }

void check_zone(const SphereZone& z) {
  if (!(z.phi_min >= -90 && z.phi_max <= 90 && z.phi_min <= z.phi_max)) {
    throw Error("view sphere: the elevations must satisfy -90 <= phi_min <= phi_max <= 90 (got phi_min " +
                std::to_string(z.phi_min) + ", phi_max " + std::to_string(z.phi_max) + ")");
  }
  if (!(z.theta_min <= z.theta_max && z.theta_max - z.theta_min <= 360)) {
    throw Error("view sphere: the azimuths must satisfy theta_min <= theta_max <= theta_min + 360 (got theta_min " +
                std::to_string(z.theta_min) + ", theta_max " + std::to_string(z.theta_max) + ")");
  }
}

bool in_zone(const SphereZone& z, const Viewpoint& v) {
  constexpr double kSlack = 1e-9;
  if (v.phi < z.phi_min - kSlack || v.phi > z.phi_max + kSlack) return false;
  if (z.theta_max - z.theta_min >= 360 - kSlack) return true;
  const double turn = std::fmod(v.theta - z.theta_min + 720.0, 360.0);
  // At a pole every azimuth is the same point.
  return turn <= z.theta_max - z.theta_min + kSlack || std::abs(v.phi) > 90 - 1e-6;
}

Viewpoint viewpoint_of(const Eigen::Vector3d& d) {
  const Eigen::Vector3d u = d.normalized();
  const double horizontal = std::hypot(u.x(), u.y());
  const double theta = horizontal < 1e-12 ? 0.0 : degrees(std::atan2(u.y(), u.x()));
  return {theta < 0 ? theta + 360 : theta, degrees(std::atan2(u.z(), horizontal)), 0};
}

std::vector<Viewpoint> fibonacci(const SphereZone& z, int count) {
  const double z_min = std::sin(z.phi_min * M_PI / 180), z_max = std::sin(z.phi_max * M_PI / 180);
  const double golden = (std::sqrt(5.0) - 1) / 2;  // 1/φ: the azimuth step as a share of the turn
  const bool full_turn = z.theta_max - z.theta_min >= 360;
  std::vector<Viewpoint> out;
  out.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double height = z_min + (z_max - z_min) * (i + 0.5) / count;
    const double share = std::fmod(i * golden, 1.0);
    // A partial turn maps the unit share onto the zone's azimuths; the ends of a full turn are one.
    const double theta = z.theta_min + share * (z.theta_max - z.theta_min);
    out.push_back(
        {full_turn ? std::fmod(theta + 360, 360) : theta, degrees(std::asin(std::clamp(height, -1.0, 1.0))), 0});
  }
  return out;
}

std::vector<Viewpoint> icosahedral(const SphereZone& zone, int subdivisions) {
  const double g = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> vertices = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
                                           {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
  for (auto& v : vertices) v.normalize();
  std::vector<std::array<int, 3>> faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                           {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                           {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                           {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      if (auto it = midpoints.find(key); it != midpoints.end()) return it->second;
      vertices.push_back((vertices[static_cast<std::size_t>(a)] + vertices[static_cast<std::size_t>(b)]).normalized());
      return midpoints[key] = static_cast<int>(vertices.size()) - 1;
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto& f : faces) {
      const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({f[1], bc, ab});
      finer.push_back({f[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    faces = std::move(finer);
  }
  std::vector<Viewpoint> out;
  for (const auto& v : vertices) {
    const Viewpoint p = viewpoint_of(v);
    if (in_zone(zone, p)) out.push_back(p);
  }
  return out;
}

}  // namespace

Eigen::Vector3d view_direction(const Viewpoint& v) {
  const double theta = v.theta * M_PI / 180, phi = v.phi * M_PI / 180;
  return {std::cos(phi) * std::cos(theta), std::cos(phi) * std::sin(theta), std::sin(phi)};
}

std::vector<Viewpoint> sample_sphere(const SphereZone& zone, int count, SphereSampling sampling) {
  check_zone(zone);
  if (sampling == SphereSampling::fibonacci && count < 1) {
    throw Error("view sphere: views must be at least 1 (got " + std::to_string(count) + ")");
  }
  if (sampling == SphereSampling::icosahedral && (count < 0 || count > 7)) {
    throw Error("view sphere: icosahedral subdivisions must be 0..7 (got " + std::to_string(count) + ")");
  }
  std::vector<Viewpoint> out =
      sampling == SphereSampling::fibonacci ? fibonacci(zone, count) : icosahedral(zone, count);
  if (out.empty()) {
    throw Error("view sphere: no viewpoint of the icosahedron lies in the zone theta " +
                std::to_string(zone.theta_min) + ".." + std::to_string(zone.theta_max) + ", phi " +
                std::to_string(zone.phi_min) + ".." + std::to_string(zone.phi_max) + " (widen it, or subdivide more)");
  }
  return out;
}

}  // namespace vp::render
