#include "thinning.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace vp::edges {

namespace {

// Whether a pixel whose neighbours P2..P9 (N, NE, E, SE, S, SW, W, NW; bit i-2 for Pi) are ink may
// go in sub-iteration `pass`: 2 <= B <= 6 neighbours, exactly A = 1 background-to-ink transition
// around it, and the pass's two products of side neighbours zero (Zhang & Suen, 1984).
std::array<std::uint8_t, 256> removable_table(int pass) {
  std::array<std::uint8_t, 256> table{};
  for (int bits = 0; bits < 256; ++bits) {
    auto p = [&](int i) { return (bits >> (i - 2)) & 1; };
    int transitions = 0, neighbours = 0;
    for (int i = 2; i <= 9; ++i) {
      neighbours += p(i);
      transitions += p(i) == 0 && p(i == 9 ? 2 : i + 1) == 1;
    }
    const int m1 = pass == 0 ? p(2) * p(4) * p(6) : p(2) * p(4) * p(8);
    const int m2 = pass == 0 ? p(4) * p(6) * p(8) : p(2) * p(6) * p(8);
    table[static_cast<std::size_t>(bits)] =
        transitions == 1 && neighbours >= 2 && neighbours <= 6 && m1 == 0 && m2 == 0;
  }
  return table;
}

}  // namespace

cv::Mat zhang_suen_thinning(const cv::Mat& binary) {
  static const std::array<std::array<std::uint8_t, 256>, 2> removable{removable_table(0), removable_table(1)};
  cv::Mat image = (binary != 0) / 255;  // 0/1
  const auto step = static_cast<std::ptrdiff_t>(image.step);
  std::vector<uchar*> alive;  // interior ink pixels that may still go
  for (int y = 1; y + 1 < image.rows; ++y) {
    uchar* row = image.ptr<uchar>(y);
    for (int x = 1; x + 1 < image.cols; ++x) {
      if (row[x] != 0) alive.push_back(row + x);
    }
  }
  std::vector<uchar*> doomed;
  for (bool changed = true; changed;) {
    changed = false;
    for (int pass = 0; pass < 2; ++pass) {
      doomed.clear();
      std::size_t kept = 0;
      for (uchar* p : alive) {
        const unsigned bits = p[-step] | p[-step + 1] << 1 | p[1] << 2 | p[step + 1] << 3 | p[step] << 4 |
                              p[step - 1] << 5 | p[-1] << 6 | p[-step - 1] << 7;
        if (removable[static_cast<std::size_t>(pass)][bits] != 0)
          doomed.push_back(p);
        else
          alive[kept++] = p;
      }
      alive.resize(kept);
      for (uchar* p : doomed) *p = 0;  // all at once, after the whole pass has looked
      changed = changed || !doomed.empty();
    }
  }
  return image * 255;
}

}  // namespace vp::edges
