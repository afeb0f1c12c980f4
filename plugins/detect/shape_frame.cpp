#include "shape_frame.hpp"

#include <algorithm>
#include <cmath>
#include <vp/error.hpp>

namespace vp::detect {

namespace {

OrientedPoints thinned(const OrientedPoints& in, int max_points) {
  if (static_cast<int>(in.size()) <= max_points) return in;
  OrientedPoints out;
  const double step = static_cast<double>(in.size()) / max_points;
  for (int i = 0; i < max_points; ++i) {
    const auto k = static_cast<std::size_t>(i * step);
    out.points.push_back(in.points[k]);
    out.orientations.push_back(in.orientations[k]);
  }
  return out;
}

float folded(double angle) {
  double a = std::fmod(angle, M_PI);
  if (a < 0) a += M_PI;
  return static_cast<float>(a >= M_PI ? 0.0 : a);
}

}  // namespace

OrientedPoints map_points(const OrientedPoints& in, const cv::Matx33d& H) {
  OrientedPoints out;
  out.points.reserve(in.size());
  out.orientations.reserve(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    const cv::Point2f p = in.points[i];
    const double w = H(2, 0) * p.x + H(2, 1) * p.y + H(2, 2);
    const double x = (H(0, 0) * p.x + H(0, 1) * p.y + H(0, 2)) / w;
    const double y = (H(1, 0) * p.x + H(1, 1) * p.y + H(1, 2)) / w;
    // d(x, y)/d(p) applied to the tangent (cos o, sin o).
    const double c = std::cos(in.orientations[i]), s = std::sin(in.orientations[i]);
    const double dx = (H(0, 0) - x * H(2, 0)) * c + (H(0, 1) - x * H(2, 1)) * s;
    const double dy = (H(1, 0) - y * H(2, 0)) * c + (H(1, 1) - y * H(2, 1)) * s;
    out.points.emplace_back(static_cast<float>(x), static_cast<float>(y));
    out.orientations.push_back(folded(std::atan2(dy, dx)));
  }
  return out;
}

ShapeFrame::ShapeFrame(const PartShape& shape, const OrientedPoints& points, const FrameSettings& settings)
    : settings_(settings) {
  const double scale = settings.fill * settings.size / shape.length;
  const double c = std::cos(-shape.angle) * scale, s = std::sin(-shape.angle) * scale;
  const double half = settings.size / 2.0;
  // q = scale · R(-angle) · (p - centre) + (half, half)
  from_image_ = cv::Matx33d(c, -s, half - (c * shape.centre.x - s * shape.centre.y),  //
                            s, c, half - (s * shape.centre.x + c * shape.centre.y),   //
                            0, 0, 1);
  const OrientedPoints in_frame = map_points(points, from_image_);
  points_ = thinned(in_frame, settings.max_points);

  fdcm::FieldSettings field;
  field.channels = settings.channels;
  field.truncation = std::clamp(settings.truncation * settings.size, 1.0, fdcm::FieldSettings::kMaxTruncation);
  field.direction_cost = settings.direction_cost;
  const cv::Size size(settings.size, settings.size);
  const fdcm::Channels channels(settings.channels, size);
  fdcm::ChannelPixels pixels;
  pixels.pixels.resize(static_cast<std::size_t>(settings.channels));
  for (std::size_t i = 0; i < in_frame.size(); ++i) {
    const cv::Point p(static_cast<int>(std::lround(in_frame.points[i].x)),
                      static_cast<int>(std::lround(in_frame.points[i].y)));
    if (p.x < 0 || p.y < 0 || p.x >= size.width || p.y >= size.height) continue;
    pixels.pixels[static_cast<std::size_t>(channels.channel_of(in_frame.orientations[i]))].push_back(p);
  }
  for (auto& list : pixels.pixels) {
    std::sort(list.begin(), list.end(), [](cv::Point a, cv::Point b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  field_ = std::make_shared<const fdcm::DirectionalField>(pixels, size, field);
}

double directional_cost(const OrientedPoints& points, const cv::Matx33d& M, double turn,
                        const fdcm::DirectionalField& field) {
  if (points.size() == 0) return 1.0;
  const int width = field.size().width, height = field.size().height;
  // A tangent's channel is floor((o + turn) · q/π) mod q; with o in [0, π) and the turn's share
  // folded into [q, 2q) the sum stays positive, so truncation floors it.
  const int q = field.channels().count();
  const double per_radian = q / M_PI;
  const double shift = std::fmod(turn * per_radian, q) + q + (turn * per_radian < 0 ? q : 0);
  const double cap = field.cap();
  double sum = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const cv::Point2f p = points.points[i];
    const double w = M(2, 0) * p.x + M(2, 1) * p.y + M(2, 2);
    const double fx = (M(0, 0) * p.x + M(0, 1) * p.y + M(0, 2)) / w;
    const double fy = (M(1, 0) * p.x + M(1, 1) * p.y + M(1, 2)) / w;
    if (!(w > 1e-12) || !(fx > -0.5 && fy > -0.5 && fx < width - 0.5 && fy < height - 0.5)) {
      sum += 1;  // behind the camera, or outside the frame
      continue;
    }
    const int x = static_cast<int>(fx + 0.5), y = static_cast<int>(fy + 0.5);  // both > -0.5: truncation rounds
    const int c = static_cast<int>(points.orientations[i] * per_radian + shift) % q;
    sum += std::min(1.0, field.cost_at(c, x, y) / cap);
  }
  return sum / static_cast<double>(points.size());
}

}  // namespace vp::detect
