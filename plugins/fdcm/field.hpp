#pragma once
// The directional distance field of a query (Liu et al., CVPR 2010, section 3): for every pixel x
// and orientation channel i,
//
//   DT3(x, i) = min over query edge pixels u of  min(τ, |x - u|) + λ · steps(i, channel(u))
//
// capped at τ, where steps() counts channels around the circle of orientations (λ is the cost of
// one channel step, the reference's DIRECTIONAL_COST). Stored as prefix sums along each
// channel's digital lines (fdcm/channels.hpp), so the summed cost of any template segment at any
// translation is two reads.
//
// Built in one sweep over bands of rows: each channel's truncated Euclidean distances are stamped
// from precomputed disk profiles around the runs of that channel's edge pixels (edges are sparse;
// a full distance transform per channel wastes its time on empty space), then the circular
// min-plus pass across orientations, then the prefix sums — so only the prefix sums, 4 bytes per
// pixel and channel, ever reach memory. Distances are fixed point (1/128 px).
//
// A y-major channel's prefix sums are stored row by row: a pixel continues the row above it,
// so a whole row is one vector step. An x-major channel's are stored column by column (the
// plane transposed): its lines step along x, and a pixel continues the column before it, so a
// band's column is one vector step too.
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>
#include <vp/vision/line_set.hpp>

#include "channels.hpp"
#include "page_buffer.hpp"

namespace vp::fdcm {

struct FieldSettings {
  int channels = 60;            // q
  double truncation = 30;       // τ, pixels; at most 127
  double direction_cost = 0.5;  // λ, pixels per channel step
};

// Why settings cannot build a field, or "".
std::string field_settings_problem(const FieldSettings& s);

inline constexpr int kFixedPointOne = 128;  // distance units per pixel

// A query's edge pixels, split by orientation channel.
struct ChannelPixels {
  std::vector<std::vector<cv::Point>> pixels;  // per channel, sorted by (y, x), no duplicates
};

// Rasterises each segment (8-connected, clipped to the image) into the channel of its orientation.
ChannelPixels rasterize(const std::vector<LineSegment>& segments, cv::Size size, const Channels& channels);

// A query's edges, kept so that its field can be built at any scale: fitted segments (each
// rasterised into the channel of its orientation, as the reference does) or edge pixels with
// their own orientations.
struct QueryEdges {
  cv::Size size;
  std::vector<LineSegment> lines;
  std::vector<cv::Point> pixels;
  std::vector<float> orientations;  // one per pixel

  static QueryEdges from_lines(std::vector<LineSegment> lines, cv::Size size);
  static QueryEdges from_edge_map(const cv::Mat& edges, const cv::Mat& orientation);
  // The size of the query scaled by `sigma` (at least 1x1).
  [[nodiscard]] cv::Size scaled_size(double sigma) const;
  // The channel pixels of the query scaled by `sigma` (coordinates times sigma).
  [[nodiscard]] ChannelPixels at_scale(double sigma, const Channels& channels) const;
};

class DirectionalField {
 public:
  DirectionalField(const ChannelPixels& edges, cv::Size size, const FieldSettings& settings);
  // Rebuilds for another query with the same settings, reusing the memory where it suffices.
  void rebuild(const ChannelPixels& edges, cv::Size size);

  [[nodiscard]] cv::Size size() const { return size_; }
  [[nodiscard]] const FieldSettings& settings() const { return settings_; }
  [[nodiscard]] const Channels& channels() const { return channels_; }
  [[nodiscard]] std::size_t edge_pixels() const { return edge_pixels_; }
  [[nodiscard]] std::size_t bytes() const { return plane_size_ * static_cast<std::size_t>(settings_.channels) * sizeof(std::uint32_t); }

  // Prefix sum of channel c at (x, y), in fixed-point units modulo 2^32; 0 just outside the image
  // (x = -1 or width, y = -1), where lines start.
  [[nodiscard]] std::uint32_t prefix(int c, int x, int y) const { return prefix_.data()[index(c, x, y)]; }
  // The fixed-point DT3 value of one pixel (a difference of two prefix sums).
  [[nodiscard]] std::uint32_t cost_at(int c, int x, int y) const;
  // Summed fixed-point cost of the n + 1 pixels from `start` along channel c's line; every
  // pixel must lie inside the image.
  [[nodiscard]] std::uint32_t line_sum(int c, cv::Point start, int n) const;

  // Raw access for the matcher's inner loop: (x, y) of channel c is at plane(c)[x * step_x(c) +
  // y * step_y(c)], for x in [-1, width] and y in [-1, height).
  [[nodiscard]] const std::uint32_t* plane(int c) const { return prefix_.data() + static_cast<std::size_t>(c) * plane_size_ + origin(c); }
  [[nodiscard]] std::ptrdiff_t step_x(int c) const { return channels_.lines(c).x_major ? column_stride_ : 1; }
  [[nodiscard]] std::ptrdiff_t step_y(int c) const { return channels_.lines(c).x_major ? 1 : row_stride_; }

 private:
  [[nodiscard]] std::ptrdiff_t origin(int c) const { return step_x(c) + step_y(c); }  // (0, 0) past the zero border
  [[nodiscard]] std::size_t index(int c, int x, int y) const {
    return static_cast<std::size_t>(static_cast<std::ptrdiff_t>(c) * static_cast<std::ptrdiff_t>(plane_size_) + origin(c) + x * step_x(c) +
                                    y * step_y(c));
  }

  cv::Size size_;
  FieldSettings settings_;
  Channels channels_;
  std::size_t edge_pixels_ = 0;
  std::ptrdiff_t row_stride_ = 0;     // y-major planes: width + 2, a zero column each side
  std::ptrdiff_t column_stride_ = 0;  // x-major planes: height + 1, a zero row on top
  std::size_t plane_size_ = 0;        // (width + 2) * (height + 1) either way
  PageBuffer prefix_;
  std::vector<std::int16_t> band_;  // one band of rows' distances, every channel
};

}  // namespace vp::fdcm
