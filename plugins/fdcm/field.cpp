#include "field.hpp"

#include <algorithm>
#include <cmath>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <stdexcept>
#include <string>

namespace vp::fdcm {

namespace {

using Fixed = std::int16_t;  // τ·128 + λ·128 stays below 2^15 for τ <= 127

// The hot loops are compiled twice, for AVX2 and for the x86-64 baseline, and picked at load time.
#if defined(__x86_64__) && defined(__linux__) && !defined(VP_NO_CLONES)
#define VP_HOT __attribute__((target_clones("avx2", "default")))
#else
#define VP_HOT
#endif

constexpr int kBandRows = 16;

// A run of consecutive edge pixels of one channel along its major axis: a row stretch
// (x0..x1 at y) for x-major channels, a column stretch (y0..y1 at x) for y-major ones.
struct Run {
  int fixed;      // the row (horizontal run) or column (vertical run)
  int from, to;   // inclusive
};

struct ChannelRuns {
  bool horizontal = true;
  std::vector<Run> runs;  // sorted by their first row
  int max_rows = 1;       // rows spanned by the tallest run
};

ChannelRuns runs_of(const std::vector<cv::Point>& pixels, bool horizontal) {
  ChannelRuns out;
  out.horizontal = horizontal;
  if (horizontal) {  // pixels are sorted by (y, x)
    for (const cv::Point& p : pixels) {
      if (!out.runs.empty() && out.runs.back().fixed == p.y && out.runs.back().to == p.x - 1) {
        out.runs.back().to = p.x;
      } else {
        out.runs.push_back({p.y, p.x, p.x});
      }
    }
    return out;
  }
  std::vector<cv::Point> by_column(pixels);
  std::sort(by_column.begin(), by_column.end(), [](cv::Point a, cv::Point b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  for (const cv::Point& p : by_column) {
    if (!out.runs.empty() && out.runs.back().fixed == p.x && out.runs.back().to == p.y - 1) {
      out.runs.back().to = p.y;
    } else {
      out.runs.push_back({p.x, p.y, p.y});
    }
  }
  std::sort(out.runs.begin(), out.runs.end(), [](const Run& a, const Run& b) { return a.from < b.from; });
  for (const Run& r : out.runs) out.max_rows = std::max(out.max_rows, r.to - r.from + 1);
  return out;
}

// profile[dy][k]: fixed-point min(τ, sqrt(k² + dy²)) for k = 0..reach[dy]; reach[dy] is the
// widest k still within τ (-1 when the whole row is beyond τ).
struct Disk {
  int radius = 0;
  Fixed cap = 0;
  std::vector<std::vector<Fixed>> profile;
  std::vector<int> reach;

  explicit Disk(double tau) : radius(static_cast<int>(std::floor(tau))), cap(static_cast<Fixed>(std::lround(tau * kFixedPointOne))) {
    profile.resize(static_cast<std::size_t>(radius) + 1);
    reach.resize(static_cast<std::size_t>(radius) + 1);
    for (int dy = 0; dy <= radius; ++dy) {
      const double span2 = tau * tau - static_cast<double>(dy) * dy;
      const int r = span2 < 0 ? -1 : static_cast<int>(std::floor(std::sqrt(span2)));
      reach[static_cast<std::size_t>(dy)] = r;
      auto& row = profile[static_cast<std::size_t>(dy)];
      for (int k = 0; k <= r; ++k) {
        const double d = std::sqrt(static_cast<double>(k) * k + static_cast<double>(dy) * dy);
        row.push_back(static_cast<Fixed>(std::min<long>(std::lround(d * kFixedPointOne), cap)));
      }
    }
  }
};

inline void lower(Fixed* row, const Fixed* values, int n) {
  for (int i = 0; i < n; ++i) row[i] = std::min(row[i], values[i]);
}
inline void lower_reversed(Fixed* row, const Fixed* values, int n) {  // row[i] vs values[n-1-i]
  for (int i = 0; i < n; ++i) row[i] = std::min(row[i], values[n - 1 - i]);
}
inline void lower_flat(Fixed* row, Fixed value, int n) {
  for (int i = 0; i < n; ++i) row[i] = std::min(row[i], value);
}

// Stamps one run's truncated distances onto image row y (buffer `row` of `width`).
[[gnu::always_inline]] inline void stamp(const Run& run, bool horizontal, int y, const Disk& disk, Fixed* row, int width) {
  if (horizontal) {
    const int dy = std::abs(y - run.fixed);
    if (dy > disk.radius) return;
    const int r = disk.reach[static_cast<std::size_t>(dy)];
    if (r < 0) return;
    const Fixed* p = disk.profile[static_cast<std::size_t>(dy)].data();
    // Left ramp: x = run.from - k for k = r..1; middle: the run itself at distance dy; right ramp.
    const int left = std::max(0, run.from - r), right = std::min(width - 1, run.to + r);
    if (left < run.from) {
      const int n = run.from - left;  // x = left .. run.from-1  <->  k = n .. 1
      lower_reversed(row + left, p + 1, n);
    }
    const int m0 = std::max(0, run.from), m1 = std::min(width - 1, run.to);
    if (m0 <= m1) lower_flat(row + m0, p[0], m1 - m0 + 1);
    if (right > run.to) lower(row + run.to + 1, p + 1, right - run.to);
    return;
  }
  const int dy = y < run.from ? run.from - y : (y > run.to ? y - run.to : 0);
  if (dy > disk.radius) return;
  const int r = disk.reach[static_cast<std::size_t>(dy)];
  if (r < 0) return;
  const Fixed* p = disk.profile[static_cast<std::size_t>(dy)].data();
  const int x = run.fixed;
  const int left = std::max(0, x - r), right = std::min(width - 1, x + r);
  if (left < x) lower_reversed(row + left, p + 1, x - left);
  row[x] = std::min(row[x], p[0]);
  if (right > x) lower(row + x + 1, p + 1, right - x);
}

// Circular min-plus across channels, per pixel: D[i] = min_j D[j] + λ·steps(i, j). A value
// travels at most q/2 steps the short way round (and no further than τ/λ before it cannot win),
// so one round plus that many more channels each way settles it.
[[gnu::always_inline]] inline void cross_orientation(Fixed* const* planes, int q, int width, Fixed lambda, Fixed cap) {
  if (q < 2) return;
  const int reach = lambda > 0 ? std::min(q / 2, (cap + lambda - 1) / lambda) : q / 2;
  for (int k = 1; k < q + reach; ++k) {
    const Fixed* __restrict prev = planes[(k - 1) % q];
    Fixed* __restrict cur = planes[k % q];
    for (int x = 0; x < width; ++x) cur[x] = std::min<Fixed>(cur[x], static_cast<Fixed>(prev[x] + lambda));
  }
  for (int k = q + reach - 2; k >= 0; --k) {
    const Fixed* __restrict next = planes[(k + 1) % q];
    Fixed* __restrict cur = planes[k % q];
    for (int x = 0; x < width; ++x) cur[x] = std::min<Fixed>(cur[x], static_cast<Fixed>(next[x] + lambda));
  }
}

// One row of every channel's distances, then the cross-orientation pass over them.
VP_HOT void distance_row(const std::vector<ChannelRuns>& runs, const Disk& disk, int y, int width, Fixed lambda, Fixed* const* planes) {
  const int q = static_cast<int>(runs.size());
  for (int c = 0; c < q; ++c) {
    Fixed* row = planes[c];
    std::fill(row, row + width, disk.cap);
    const ChannelRuns& cr = runs[static_cast<std::size_t>(c)];
    // Runs that can reach row y start at most radius + tallest run rows above it.
    const int first_row = y - disk.radius - (cr.horizontal ? 0 : cr.max_rows - 1);
    auto it = std::lower_bound(cr.runs.begin(), cr.runs.end(), first_row,
                               [&](const Run& run, int v) { return (cr.horizontal ? run.fixed : run.from) < v; });
    for (; it != cr.runs.end() && (cr.horizontal ? it->fixed : it->from) <= y + disk.radius; ++it) stamp(*it, cr.horizontal, y, disk, row, width);
  }
  cross_orientation(planes, q, width, lambda, disk.cap);
}

// Prefix sums of a y-major channel for one row: the predecessor of (x, y) is (x - shift, y - 1).
VP_HOT void prefix_row(const Fixed* __restrict d, const std::uint32_t* __restrict above, std::uint32_t* __restrict out, int width,
                       std::ptrdiff_t shift) {
  for (int x = 0; x < width; ++x) out[x] = static_cast<std::uint32_t>(d[x]) + above[x - shift];
}

// Prefix sums of an x-major channel for a band of rows, column by column in the lines' direction:
// the predecessor of (x, y) is (x - sign, y - back[u]), and back[u] is the same for every row, so
// the band's rows advance together (the row above the band is already final). Rows is a
// compile-time count so that the band's running sums stay in registers.
template <int Rows>
void prefix_band_x_major(const ChannelLines& lines, const Fixed* d, std::ptrdiff_t d_stride, std::uint32_t* out, std::ptrdiff_t out_stride,
                         int width) {
  std::uint32_t acc[Rows + 1] = {};  // acc[0]: the row above the band; acc[r + 1]: row r — at the previous column
  const std::uint32_t* above = out - out_stride;
  const int sign = lines.sign;
  const int* back = lines.back.data();
  for (int u = 0; u < width; ++u) {
    const int x = sign > 0 ? u : width - 1 - u;
    acc[0] = above[x - sign];
    if (back[u] != 0) {
      for (int r = Rows - 1; r >= 0; --r) acc[r + 1] = static_cast<std::uint32_t>(d[r * d_stride + x]) + acc[r];
    } else {
      for (int r = 0; r < Rows; ++r) acc[r + 1] += static_cast<std::uint32_t>(d[r * d_stride + x]);
    }
    for (int r = 0; r < Rows; ++r) out[r * out_stride + x] = acc[r + 1];
  }
}

void prefix_band_x_major(const ChannelLines& lines, const Fixed* d, std::ptrdiff_t d_stride, std::uint32_t* out, std::ptrdiff_t out_stride,
                         int rows, int width) {
  if (rows == kBandRows) return prefix_band_x_major<kBandRows>(lines, d, d_stride, out, out_stride, width);
  for (int r = 0; r < rows; ++r) {  // the last, partial band: one row at a time
    prefix_band_x_major<1>(lines, d + r * d_stride, d_stride, out + r * out_stride, out_stride, width);
  }
}

}  // namespace

std::string field_settings_problem(const FieldSettings& s) {
  if (s.channels < 1 || s.channels > 360) return "channels must be in 1..360, got " + std::to_string(s.channels);
  if (!std::isfinite(s.truncation) || s.truncation <= 0 || s.truncation > 127) {
    return "truncation (tau) must be a number in (0, 127] pixels, got " + std::to_string(s.truncation);
  }
  if (!std::isfinite(s.direction_cost) || s.direction_cost < 0) {
    return "direction_cost (lambda) must be a number >= 0, got " + std::to_string(s.direction_cost);
  }
  return "";
}

ChannelPixels rasterize(const std::vector<LineSegment>& segments, cv::Size size, const Channels& channels) {
  ChannelPixels out;
  out.pixels.resize(static_cast<std::size_t>(channels.count()));
  const cv::Rect bounds(0, 0, size.width, size.height);
  for (const LineSegment& s : segments) {
    auto& list = out.pixels[static_cast<std::size_t>(channels.channel_of(s.orientation()))];
    const cv::Point a(cvRound(s.a.x), cvRound(s.a.y)), b(cvRound(s.b.x), cvRound(s.b.y));
    cv::Point ca = a, cb = b;
    if (!cv::clipLine(bounds, ca, cb)) continue;
    cv::LineIterator it(ca, cb, 8);
    for (int i = 0; i < it.count; ++i, ++it) list.push_back(it.pos());
  }
  for (auto& list : out.pixels) {
    std::sort(list.begin(), list.end(), [](cv::Point a, cv::Point b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return out;
}

QueryEdges QueryEdges::from_lines(std::vector<LineSegment> lines, cv::Size size) {
  QueryEdges q;
  q.size = size;
  q.lines = std::move(lines);
  return q;
}

QueryEdges QueryEdges::from_edge_map(const cv::Mat& edges, const cv::Mat& orientation) {
  QueryEdges q;
  q.size = edges.size();
  cv::findNonZero(edges, q.pixels);
  q.orientations.reserve(q.pixels.size());
  for (const cv::Point& p : q.pixels) q.orientations.push_back(orientation.at<float>(p));
  return q;
}

cv::Size QueryEdges::scaled_size(double sigma) const {
  return {std::max(1, static_cast<int>(std::lround(size.width * sigma))), std::max(1, static_cast<int>(std::lround(size.height * sigma)))};
}

ChannelPixels QueryEdges::at_scale(double sigma, const Channels& channels) const {
  const cv::Size scaled = scaled_size(sigma);
  if (!lines.empty() || pixels.empty()) {
    std::vector<LineSegment> moved(lines);
    for (LineSegment& s : moved) s = {s.a * static_cast<float>(sigma), s.b * static_cast<float>(sigma)};
    return rasterize(moved, scaled, channels);
  }
  ChannelPixels out;
  out.pixels.resize(static_cast<std::size_t>(channels.count()));
  const cv::Rect bounds({0, 0}, scaled);
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const cv::Point p(static_cast<int>(std::lround(pixels[i].x * sigma)), static_cast<int>(std::lround(pixels[i].y * sigma)));
    if (bounds.contains(p)) out.pixels[static_cast<std::size_t>(channels.channel_of(orientations[i]))].push_back(p);
  }
  for (auto& list : out.pixels) {
    std::sort(list.begin(), list.end(), [](cv::Point a, cv::Point b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return out;
}

DirectionalField::DirectionalField(const ChannelPixels& edges, cv::Size size, const FieldSettings& settings)
    : settings_(settings), channels_(1, {1, 1}) {
  if (std::string problem = field_settings_problem(settings); !problem.empty()) throw std::invalid_argument(problem);
  rebuild(edges, size);
}

void DirectionalField::rebuild(const ChannelPixels& edges, cv::Size size) {
  const FieldSettings& settings = settings_;
  if (size.width < 1 || size.height < 1) throw std::invalid_argument("directional field: empty query image");
  if (static_cast<int>(edges.pixels.size()) != settings.channels) throw std::invalid_argument("directional field: edge pixels for another channel count");
  if (size != size_ || channels_.count() != settings.channels) channels_ = Channels(settings.channels, size);
  size_ = size;
  const int q = settings.channels, width = size.width, height = size.height;
  stride_ = width + 2;
  plane_size_ = static_cast<std::size_t>(stride_) * static_cast<std::size_t>(height + 1);
  prefix_.reserve(plane_size_ * static_cast<std::size_t>(q));
  // Only the zero border is cleared: the sweep writes every other element.
  for (int c = 0; c < q; ++c) {
    std::uint32_t* plane = prefix_.data() + static_cast<std::size_t>(c) * plane_size_;
    std::fill(plane, plane + stride_, 0u);
    for (int y = 0; y < height; ++y) plane[(y + 1) * stride_] = plane[(y + 1) * stride_ + width + 1] = 0;
  }
  edge_pixels_ = 0;

  std::vector<ChannelRuns> runs(static_cast<std::size_t>(q));
  for (int c = 0; c < q; ++c) {
    edge_pixels_ += edges.pixels[static_cast<std::size_t>(c)].size();
    runs[static_cast<std::size_t>(c)] = runs_of(edges.pixels[static_cast<std::size_t>(c)], channels_.lines(c).x_major);
  }
  const Disk disk(settings.truncation);
  const Fixed lambda = static_cast<Fixed>(std::min<long>(std::lround(settings.direction_cost * kFixedPointOne), disk.cap));

  // Per band: distances of every channel for kBandRows rows (rows in parallel), then the prefix
  // sums (channels in parallel; each row continues the row above it).
  std::vector<Fixed> band(static_cast<std::size_t>(q) * kBandRows * static_cast<std::size_t>(width));
  auto band_row = [&](int c, int r) { return band.data() + (static_cast<std::size_t>(c) * kBandRows + static_cast<std::size_t>(r)) * static_cast<std::size_t>(width); };

  for (int y0 = 0; y0 < height; y0 += kBandRows) {
    const int rows = std::min(kBandRows, height - y0);
    tbb::parallel_for(tbb::blocked_range<int>(0, rows), [&](const tbb::blocked_range<int>& range) {
      std::vector<Fixed*> planes(static_cast<std::size_t>(q));
      for (int r = range.begin(); r < range.end(); ++r) {
        for (int c = 0; c < q; ++c) planes[static_cast<std::size_t>(c)] = band_row(c, r);
        distance_row(runs, disk, y0 + r, width, lambda, planes.data());
      }
    });
    tbb::parallel_for(tbb::blocked_range<int>(0, q), [&](const tbb::blocked_range<int>& range) {
      for (int c = range.begin(); c < range.end(); ++c) {
        const ChannelLines& lines = channels_.lines(c);
        std::uint32_t* band_out = prefix_.data() + static_cast<std::size_t>(c) * plane_size_ + stride_ + 1 + static_cast<std::ptrdiff_t>(y0) * stride_;
        if (lines.x_major) {
          prefix_band_x_major(lines, band_row(c, 0), width, band_out, stride_, rows, width);
          continue;
        }
        for (int r = 0; r < rows; ++r) {
          const int y = y0 + r;
          std::uint32_t* out = band_out + static_cast<std::ptrdiff_t>(r) * stride_;
          prefix_row(band_row(c, r), out - stride_, out, width, lines.sign * lines.back[static_cast<std::size_t>(y)]);
        }
      }
    });
  }
}

std::uint32_t DirectionalField::cost_at(int c, int x, int y) const {
  const cv::Point prev = channels_.lines(c).previous({x, y}, size_.width);
  return prefix(c, x, y) - prefix(c, prev.x, prev.y);
}

std::uint32_t DirectionalField::line_sum(int c, cv::Point start, int n) const {
  const ChannelLines& lines = channels_.lines(c);
  const cv::Point end = lines.advance(start, n, size_.width);
  const cv::Point before = lines.previous(start, size_.width);
  return prefix(c, end.x, end.y) - prefix(c, before.x, before.y);
}

}  // namespace vp::fdcm
