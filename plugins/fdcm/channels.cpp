#include "channels.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vp::fdcm {

Channels::Channels(int q, cv::Size size) {
  if (q < 1) throw std::invalid_argument("orientation channels: need at least 1, got " + std::to_string(q));
  lines_.resize(static_cast<std::size_t>(q));
  for (int c = 0; c < q; ++c) {
    const double theta = centre(c);
    const double cx = std::cos(theta), sy = std::sin(theta);
    ChannelLines& l = lines_[static_cast<std::size_t>(c)];
    l.x_major = std::abs(cx) >= sy;
    l.sign = cx >= 0 ? 1 : -1;
    const double t = l.x_major ? sy / std::abs(cx) : std::abs(cx) / sy;
    l.slope = t;
    // One entry past the extent: advance() may look up u + n = extent when a segment ends on the border.
    const int extent = (l.x_major ? size.width : size.height) + 1;
    l.offset.resize(static_cast<std::size_t>(std::max(extent, 1)));
    for (int u = 0; u < static_cast<int>(l.offset.size()); ++u) {
      l.offset[static_cast<std::size_t>(u)] = static_cast<int>(std::floor(u * t + 0.5));
    }
    l.back.assign(l.offset.size(), 0);
    for (std::size_t u = 1; u < l.offset.size(); ++u) l.back[u] = l.offset[u] - l.offset[u - 1];
  }
}

int Channels::channel_of(double radians) const {
  const double pi = std::numbers::pi;
  double a = std::fmod(radians, pi);
  if (a < 0) a += pi;
  const int q = count();
  return std::clamp(static_cast<int>(a / pi * q), 0, q - 1);
}

double Channels::centre(int c) const { return (c + 0.5) * std::numbers::pi / count(); }

int Channels::circular_distance(int a, int b) const {
  const int d = std::abs(a - b);
  return std::min(d, count() - d);
}

}  // namespace vp::fdcm
