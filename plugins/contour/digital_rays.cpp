#include "digital_rays.hpp"

#include <cmath>
#include <numbers>

namespace vp::contour {

std::vector<RayDirection> ray_directions(int rays, int max_length) {
  std::vector<RayDirection> directions;
  directions.reserve(static_cast<std::size_t>(rays));
  for (int j = 0; j < rays; ++j) {
    if (rays % 2 == 0 && j >= rays / 2) {  // the opposite of ray j - k/2: the very same lines
      RayDirection opposite = directions[static_cast<std::size_t>(j - rays / 2)];
      opposite.step = -opposite.step;
      directions.push_back(opposite);
      continue;
    }
    const double angle = 2.0 * std::numbers::pi * j / rays;
    double dx = std::cos(angle), dy = std::sin(angle);
    // Snap sin/cos of multiples of π/2 (6e-17, not 0) so that axis rays are exactly straight.
    if (std::abs(dx) < 1e-12) dx = 0;
    if (std::abs(dy) < 1e-12) dy = 0;
    RayDirection d;
    d.y_major = std::abs(dy) >= std::abs(dx) - 1e-12;
    const double major = d.y_major ? dy : dx, minor = d.y_major ? dx : dy;
    d.step = major > 0 ? 1 : -1;
    d.slope = minor / major;  // the line's slope; opposite directions share their lines
    if (max_length > 0) d.max_steps = static_cast<int>(std::floor(max_length / std::sqrt(1.0 + d.slope * d.slope)));
    directions.push_back(d);
  }
  return directions;
}

std::vector<int> line_offsets(int extent, double slope) {
  std::vector<int> offset(static_cast<std::size_t>(extent));
  for (int m = 0; m < extent; ++m) offset[static_cast<std::size_t>(m)] = static_cast<int>(std::floor(m * slope + 0.5));
  return offset;
}

}  // namespace vp::contour
