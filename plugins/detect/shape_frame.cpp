#include "shape_frame.hpp"

#include <algorithm>
#include <cmath>
#include <vp/error.hpp>

namespace vp::detect {

namespace {

float folded(double angle) {
  double a = std::fmod(angle, M_PI);
  if (a < 0) a += M_PI;
  return static_cast<float>(a >= M_PI ? 0.0 : a);
}

}  // namespace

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

fdcm::FieldSettings ShapeFrame::field_settings(const FrameSettings& settings) {
  fdcm::FieldSettings field;
  field.channels = settings.channels;
  field.truncation = std::clamp(settings.truncation * settings.size, 1.0, fdcm::FieldSettings::kMaxTruncation);
  field.direction_cost = settings.direction_cost;
  return field;
}

ShapeFrame::ShapeFrame(const PartShape& shape, const OrientedPoints& points, const FrameSettings& settings,
                       std::shared_ptr<fdcm::DirectionalCosts> storage)
    : settings_(settings) {
  // The size comes from the spread, not from the extent along the axis: an ambiguous axis (a
  // square's) is arbitrary, and so would be the extent along it. A bar of length L has a spread
  // of L/√12, so it spans `fill` of the frame; any other shape spans less.
  const double scale = settings.fill * settings.size / (std::sqrt(12.0) * shape.spread);
  const double c = std::cos(-shape.angle) * scale, s = std::sin(-shape.angle) * scale;
  const double half = settings.size / 2.0;
  // q = scale · R(-angle) · (p - centre) + (half, half)
  from_image_ = cv::Matx33d(c, -s, half - (c * shape.centre.x - s * shape.centre.y),  //
                            s, c, half - (s * shape.centre.x + c * shape.centre.y),   //
                            0, 0, 1);
  const OrientedPoints in_frame = map_points(points, from_image_);
  points_ = thinned(in_frame, settings.max_points);

  const fdcm::FieldSettings field = field_settings(settings);
  const cv::Rect frame(0, 0, settings.size, settings.size);
  cv::Rect box;
  for (const cv::Point2f& p : in_frame.points) {
    const cv::Point q(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
    if (frame.contains(q)) box = box.empty() ? cv::Rect(q, cv::Size(1, 1)) : box | cv::Rect(q, cv::Size(1, 1));
  }
  const int margin = static_cast<int>(std::ceil(field.truncation)) + 1;
  costs_box_ =
      box.empty() ? cv::Rect(0, 0, 1, 1) : (box - cv::Point(margin, margin) + cv::Size(2 * margin, 2 * margin)) & frame;
  const fdcm::Channels channels(settings.channels, {1, 1});
  fdcm::ChannelPixels pixels;
  pixels.pixels.resize(static_cast<std::size_t>(settings.channels));
  for (std::size_t i = 0; i < in_frame.size(); ++i) {
    const cv::Point p(static_cast<int>(std::lround(in_frame.points[i].x)),
                      static_cast<int>(std::lround(in_frame.points[i].y)));
    if (!costs_box_.contains(p)) continue;
    pixels.pixels[static_cast<std::size_t>(channels.channel_of(in_frame.orientations[i]))].push_back(p -
                                                                                                     costs_box_.tl());
  }
  for (auto& list : pixels.pixels) {
    std::sort(list.begin(), list.end(), [](cv::Point a, cv::Point b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  const fdcm::FieldSettings& kept = storage ? storage->settings() : field;
  if (storage && kept.channels == field.channels && kept.truncation == field.truncation &&
      kept.direction_cost == field.direction_cost) {
    storage->rebuild(pixels, costs_box_.size());
    costs_ = std::move(storage);
  } else {
    costs_ = std::make_shared<const fdcm::DirectionalCosts>(pixels, costs_box_.size(), field);
  }
}

double directional_cost(const OrientedPoints& points, const cv::Matx33d& M_frame, double turn,
                        const ShapeFrame& frame) {
  if (points.size() == 0) return 1.0;
  const fdcm::DirectionalCosts& field = frame.costs();
  const cv::Point box = frame.costs_box().tl();
  const cv::Matx33d M = cv::Matx33d(1, 0, -box.x, 0, 1, -box.y, 0, 0, 1) * M_frame;
  // Single precision: a pixel is found to 1e-4 of a pixel at the frames' sizes.
  const float width = static_cast<float>(field.size().width) - 0.5f;
  const float height = static_cast<float>(field.size().height) - 0.5f;
  // A tangent's channel is floor((o + turn) · q/π) mod q; with o in [0, π) and the turn's share
  // folded into [q, 2q] the sum lies in [q, 3q), so truncation floors it and two subtractions of
  // at most q fold it (no division: this loop is the detector's hot spot).
  const int q = field.channel_count();
  const double turn_channels = turn * q / M_PI;
  const auto per_radian = static_cast<float>(q / M_PI);
  const auto shift = static_cast<float>(std::fmod(turn_channels, q) + q + (turn_channels < 0 ? q : 0));
  const bool affine = M(2, 0) == 0 && M(2, 1) == 0;  // every similarity and nudge: no division per point
  const auto a = static_cast<float>(M(0, 0)), b = static_cast<float>(M(0, 1)), tx = static_cast<float>(M(0, 2)),
             c = static_cast<float>(M(1, 0)), d = static_cast<float>(M(1, 1)), ty = static_cast<float>(M(1, 2)),
             g = static_cast<float>(M(2, 0)), h = static_cast<float>(M(2, 1)), w0 = static_cast<float>(M(2, 2));
  const float per_w0 = 1.0f / w0;
  const std::uint16_t* costs = field.origin();
  const std::size_t plane = field.plane_size();
  const std::ptrdiff_t stride = field.stride();
  const int cap = field.cap();
  long sum = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float px = points.points[i].x, py = points.points[i].y;
    float r = per_w0;
    if (!affine) {
      const float w = g * px + h * py + w0;
      if (!(w > 1e-6f)) {
        sum += cap;  // behind the camera
        continue;
      }
      r = 1.0f / w;
    }
    const float fx = (a * px + b * py + tx) * r, fy = (c * px + d * py + ty) * r;
    if (!(fx > -0.5f && fy > -0.5f && fx < width && fy < height)) {
      sum += cap;  // outside the transform's box
      continue;
    }
    const int x = static_cast<int>(fx + 0.5f), y = static_cast<int>(fy + 0.5f);  // both > -0.5: truncation rounds
    int channel = static_cast<int>(points.orientations[i] * per_radian + shift) - q;
    if (channel >= q) channel -= q;
    sum += costs[static_cast<std::size_t>(channel) * plane + static_cast<std::size_t>(y * stride + x)];
  }
  return static_cast<double>(sum) / (static_cast<double>(cap) * static_cast<double>(points.size()));
}

}  // namespace vp::detect
