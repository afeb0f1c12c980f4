#pragma once
// Orientation channels and their digital lines. Channel c of q covers the tangent angles
// [c·π/q, (c+1)·π/q); its distances are integrated along digital lines of its centre direction
// θc = (c + ½)·π/q. Since θc is in (0, π), every such line runs downwards (y grows or stays).
//
// A channel is x-major when |cos θc| >= sin θc: its lines take one step in x (sign of cos θc)
// per step, and y grows by off[u] - off[u-1] in {0, 1}, off[u] = floor(u·t + ½), t = tan of
// the angle to the x axis, u = steps from the image's left (or right, when going left) border.
// Otherwise it is y-major: one step in y per step, and x moves by off[y] - off[y-1] towards the
// sign of cos θc. Every pixel lies on exactly one line of each channel, so the sum of a channel's
// costs along any stretch of line is a difference of two prefix sums (fdcm/field.hpp).
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace vp::fdcm {

struct ChannelLines {
  bool x_major = true;
  int sign = 1;             // direction of x along the line: +1 right, -1 left
  double slope = 0;         // t: minor steps per major step, in [0, 1]
  std::vector<int> offset;  // off[u] for u = 0 .. major extent (inclusive)
  std::vector<int> back;    // off[u] - off[u - 1], 0 for u = 0: the minor step to the predecessor

  // The major coordinate's step count from the border the lines start at.
  [[nodiscard]] int u_of(int x, int y, int width) const { return x_major ? (sign > 0 ? x : width - 1 - x) : y; }

  // The pixel n steps forward from (x, y) along the channel's line through it.
  [[nodiscard]] cv::Point advance(cv::Point p, int n, int width) const {
    const int u = u_of(p.x, p.y, width);
    const int minor = offset[static_cast<std::size_t>(u + n)] - offset[static_cast<std::size_t>(u)];
    return x_major ? cv::Point(p.x + sign * n, p.y + minor) : cv::Point(p.x + sign * minor, p.y + n);
  }
  // The pixel one step back: the predecessor whose prefix sum (x, y) extends. May lie one pixel
  // outside the image (at x = -1 or width, or y = -1).
  [[nodiscard]] cv::Point previous(cv::Point p, int width) const {
    const int minor = back[static_cast<std::size_t>(u_of(p.x, p.y, width))];
    return x_major ? cv::Point(p.x - sign, p.y - minor) : cv::Point(p.x - sign * minor, p.y - 1);
  }
};

class Channels {
 public:
  // q channels, with line tables long enough for an image of `size`.
  Channels(int q, cv::Size size);

  [[nodiscard]] int count() const { return static_cast<int>(lines_.size()); }
  [[nodiscard]] const ChannelLines& lines(int c) const { return lines_[static_cast<std::size_t>(c)]; }
  // The channel holding a tangent angle (any real angle; folded into [0, π)).
  [[nodiscard]] int channel_of(double radians) const;
  [[nodiscard]] double centre(int c) const;
  // Steps between two channels around the circle of orientations.
  [[nodiscard]] int circular_distance(int a, int b) const;

 private:
  std::vector<ChannelLines> lines_;
};

}  // namespace vp::fdcm
