#include "field.hpp"

#include <algorithm>
#include <cmath>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_invoke.h>
#include <stdexcept>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <string>

namespace vp::fdcm {

namespace {

using Fixed = std::int16_t;  // τ·unit + λ·unit stays below 2^15 (unit() keeps τ·unit <= 4096)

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

// profile[dy][reach[dy] + k]: fixed-point min(τ, sqrt(k² + dy²)) for k = -reach[dy]..reach[dy]
// (both sides, so that every stretch is read forwards); reach[dy] is the widest k still within τ
// (-1 when the whole row is beyond τ).
struct Disk {
  int radius = 0;
  Fixed cap = 0;
  std::vector<std::vector<Fixed>> profile;
  std::vector<int> reach;

  Disk(double tau, int unit) : radius(static_cast<int>(std::floor(tau))), cap(static_cast<Fixed>(std::lround(tau * unit))) {
    profile.resize(static_cast<std::size_t>(radius) + 1);
    reach.resize(static_cast<std::size_t>(radius) + 1);
    for (int dy = 0; dy <= radius; ++dy) {
      const double span2 = tau * tau - static_cast<double>(dy) * dy;
      const int r = span2 < 0 ? -1 : static_cast<int>(std::floor(std::sqrt(span2)));
      reach[static_cast<std::size_t>(dy)] = r;
      auto& row = profile[static_cast<std::size_t>(dy)];
      for (int k = -r; k <= r; ++k) {
        const double d = std::sqrt(static_cast<double>(k) * k + static_cast<double>(dy) * dy);
        row.push_back(static_cast<Fixed>(std::min<long>(std::lround(d * unit), cap)));
      }
    }
  }
};

inline void lower(Fixed* row, const Fixed* values, int n) {
  for (int i = 0; i < n; ++i) row[i] = std::min(row[i], values[i]);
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
    const Fixed* p = disk.profile[static_cast<std::size_t>(dy)].data() + r;  // p[k], k = -r..r
    // Left ramp: x = run.from + k for k = -r..-1; middle: the run itself at distance dy; right ramp.
    const int left = std::max(0, run.from - r), right = std::min(width - 1, run.to + r);
    if (left < run.from) lower(row + left, p + (left - run.from), run.from - left);
    const int m0 = std::max(0, run.from), m1 = std::min(width - 1, run.to);
    if (m0 <= m1) lower_flat(row + m0, p[0], m1 - m0 + 1);
    if (right > run.to) lower(row + run.to + 1, p + 1, right - run.to);
    return;
  }
  const int dy = y < run.from ? run.from - y : (y > run.to ? y - run.to : 0);
  if (dy > disk.radius) return;
  const int r = disk.reach[static_cast<std::size_t>(dy)];
  if (r < 0) return;
  const Fixed* p = disk.profile[static_cast<std::size_t>(dy)].data() + r;  // p[k], k = -r..r
  const int x = run.fixed;
  const int left = std::max(0, x - r), right = std::min(width - 1, x + r);
  lower(row + left, p + (left - x), right - left + 1);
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
VP_HOT void prefix_row(const Fixed* __restrict d, const Prefix* __restrict above, Prefix* __restrict out, int width,
                       std::ptrdiff_t shift) {
  for (int x = 0; x < width; ++x) out[x] = static_cast<Prefix>(d[x] + above[x - shift]);
}

#if defined(__SSE2__)
// The low 16 bits of each 32-bit lane of a and b, as 8 16-bit lanes (SSE2 only packs with
// saturation: sign-extend the low half first, so that nothing saturates).
[[gnu::always_inline]] inline __m128i truncate_pack(__m128i a, __m128i b) {
  return _mm_packs_epi32(_mm_srai_epi32(_mm_slli_epi32(a, 16), 16), _mm_srai_epi32(_mm_slli_epi32(b, 16), 16));
}

// Stores the 8x8 block whose columns are c[0..7] (lane r = row r) as 8 rows of 8 at `to`.
[[gnu::always_inline]] inline void store_transposed(const __m128i* c, Prefix* to, std::ptrdiff_t stride) {
  const __m128i t0 = _mm_unpacklo_epi16(c[0], c[1]), t1 = _mm_unpackhi_epi16(c[0], c[1]);
  const __m128i t2 = _mm_unpacklo_epi16(c[2], c[3]), t3 = _mm_unpackhi_epi16(c[2], c[3]);
  const __m128i t4 = _mm_unpacklo_epi16(c[4], c[5]), t5 = _mm_unpackhi_epi16(c[4], c[5]);
  const __m128i t6 = _mm_unpacklo_epi16(c[6], c[7]), t7 = _mm_unpackhi_epi16(c[6], c[7]);
  const __m128i u0 = _mm_unpacklo_epi32(t0, t2), u1 = _mm_unpackhi_epi32(t0, t2), u2 = _mm_unpacklo_epi32(t1, t3), u3 = _mm_unpackhi_epi32(t1, t3);
  const __m128i u4 = _mm_unpacklo_epi32(t4, t6), u5 = _mm_unpackhi_epi32(t4, t6), u6 = _mm_unpacklo_epi32(t5, t7), u7 = _mm_unpackhi_epi32(t5, t7);
  const __m128i rows[8] = {_mm_unpacklo_epi64(u0, u4), _mm_unpackhi_epi64(u0, u4), _mm_unpacklo_epi64(u1, u5), _mm_unpackhi_epi64(u1, u5),
                           _mm_unpacklo_epi64(u2, u6), _mm_unpackhi_epi64(u2, u6), _mm_unpacklo_epi64(u3, u7), _mm_unpackhi_epi64(u3, u7)};
  for (int r = 0; r < 8; ++r) _mm_storeu_si128(reinterpret_cast<__m128i*>(to + r * stride), rows[r]);
}
#endif

// Prefix sums of an x-major channel for a band of rows, column by column in the lines'
// direction: the predecessor of (x, y) is (x - sign, y - back[u]), the same step for every row
// of the column, so the band's rows advance together. `d` is the band's distances transposed
// (column x at d + x * Rows); `plane` points at (0, 0) of a row-major plane.
template <int Rows>
VP_HOT void prefix_band_x_major(const ChannelLines& lines, const Fixed* __restrict d, Prefix* plane, std::ptrdiff_t stride, int y0,
                                int width) {
  const int sign = lines.sign;
  const int* back = lines.back.data();
#if defined(__SSE2__)
  if constexpr (Rows == 16) {
    // The previous column's 16 sums stay in registers: reading them back from memory right after
    // storing them, one row off, defeats store forwarding and stalls every column.
    const __m128i zero = _mm_setzero_si128();
    __m128i p0 = zero, p1 = zero, p2 = zero, p3 = zero;  // column u - 1 (zeros outside the image)
    __m128i top_rows[8], bottom_rows[8];                  // rows 0-7 and 8-15 of up to 8 columns, 16-bit
    for (int u = 0; u < width; ++u) {
      const int x = sign > 0 ? u : width - 1 - u;
      const auto top = static_cast<int>(plane[(y0 - 1) * stride + x - sign]);  // the row above the band, column u - 1
      const __m128i down = _mm_set1_epi32(-back[u]);                                  // all ones where the line steps down
      auto pick = [&](__m128i same, __m128i shifted) { return _mm_or_si128(_mm_and_si128(down, shifted), _mm_andnot_si128(down, same)); };
      const __m128i s0 = pick(p0, _mm_or_si128(_mm_slli_si128(p0, 4), _mm_cvtsi32_si128(top)));
      const __m128i s1 = pick(p1, _mm_or_si128(_mm_slli_si128(p1, 4), _mm_srli_si128(p0, 12)));
      const __m128i s2 = pick(p2, _mm_or_si128(_mm_slli_si128(p2, 4), _mm_srli_si128(p1, 12)));
      const __m128i s3 = pick(p3, _mm_or_si128(_mm_slli_si128(p3, 4), _mm_srli_si128(p2, 12)));
      const Fixed* column = d + static_cast<std::ptrdiff_t>(x) * Rows;
      const __m128i d0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(column));  // distances are >= 0: widen with zeros
      const __m128i d1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(column + 8));
      p0 = _mm_add_epi32(s0, _mm_unpacklo_epi16(d0, zero));
      p1 = _mm_add_epi32(s1, _mm_unpackhi_epi16(d0, zero));
      p2 = _mm_add_epi32(s2, _mm_unpacklo_epi16(d1, zero));
      p3 = _mm_add_epi32(s3, _mm_unpackhi_epi16(d1, zero));
      // Collect 8 columns' sums as 16-bit lanes, then write them as rows: 16 stores of 8 pixels
      // instead of 128 scattered ones. Slots are filled in increasing x.
      const int slot = sign > 0 ? u % 8 : 7 - u % 8;
      top_rows[slot] = truncate_pack(p0, p1);
      bottom_rows[slot] = truncate_pack(p2, p3);
      if (u % 8 == 7) {
        const int x_min = sign > 0 ? x - 7 : x;
        store_transposed(top_rows, plane + static_cast<std::ptrdiff_t>(y0) * stride + x_min, stride);
        store_transposed(bottom_rows, plane + static_cast<std::ptrdiff_t>(y0 + 8) * stride + x_min, stride);
      } else if (u == width - 1) {  // a last, partial group: lane by lane
        const int count = u % 8 + 1;
        for (int k = 0; k < count; ++k) {
          const int column_slot = sign > 0 ? k : 7 - k, column_x = sign > 0 ? x - (count - 1 - k) : x + (count - 1 - k);
          alignas(16) Prefix upper[8], lower_half[8];
          _mm_store_si128(reinterpret_cast<__m128i*>(upper), top_rows[column_slot]);
          _mm_store_si128(reinterpret_cast<__m128i*>(lower_half), bottom_rows[column_slot]);
          Prefix* to = plane + static_cast<std::ptrdiff_t>(y0) * stride + column_x;
          for (int r = 0; r < 8; ++r) to[r * stride] = upper[r], to[(r + 8) * stride] = lower_half[r];
        }
      }
    }
    return;
  }
#endif
  for (int u = 0; u < width; ++u) {
    const int x = sign > 0 ? u : width - 1 - u;
    const Prefix* from = plane + static_cast<std::ptrdiff_t>(y0 - back[u]) * stride + (x - sign);  // the column before
    Prefix* to = plane + static_cast<std::ptrdiff_t>(y0) * stride + x;
    const Fixed* column = d + static_cast<std::ptrdiff_t>(x) * Rows;
    for (int r = Rows - 1; r >= 0; --r) to[r * stride] = static_cast<Prefix>(column[r] + from[r * stride]);
  }
}

// The band's rows of one channel transposed into columns of `Rows`.
template <int Rows>
VP_HOT void transpose_band(const Fixed* __restrict rows, std::size_t row_stride, Fixed* __restrict columns, int width) {
  for (int x = 0; x < width; ++x) {
    for (int r = 0; r < Rows; ++r) columns[static_cast<std::ptrdiff_t>(x) * Rows + r] = rows[static_cast<std::size_t>(r) * row_stride + static_cast<std::size_t>(x)];
  }
}

template <int Rows>
void prefix_band_x_major(const ChannelLines& lines, const Fixed* band_rows, std::size_t row_stride, std::vector<Fixed>& columns, Prefix* plane,
                         std::ptrdiff_t stride, int y0, int width) {
  columns.resize(static_cast<std::size_t>(width) * Rows);
  transpose_band<Rows>(band_rows, row_stride, columns.data(), width);
  prefix_band_x_major<Rows>(lines, columns.data(), plane, stride, y0, width);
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
  // The finest unit (at most 1/128 px) that still lets a 16-pixel stretch of line at τ each fit 16 bits.
  unit_ = std::clamp(static_cast<int>(65535.0 / (16.0 * settings.truncation)), 1, 128);
  cap_ = static_cast<int>(std::lround(settings.truncation * unit_));
  max_line_pixels_ = 65535 / cap_;
  stride_ = width + 2;
  plane_size_ = static_cast<std::size_t>(stride_) * static_cast<std::size_t>(height + 1);
  prefix_.reserve(plane_size_ * static_cast<std::size_t>(q));
  // Only the zero border is cleared (row -1, columns -1 and width): the sweep writes the rest.
  for (int c = 0; c < q; ++c) {
    Prefix* plane = prefix_.data() + static_cast<std::size_t>(c) * plane_size_;
    std::fill(plane, plane + stride_, Prefix{0});
    for (int y = 0; y < height; ++y) plane[(y + 1) * stride_] = plane[(y + 1) * stride_ + width + 1] = Prefix{0};
  }
  edge_pixels_ = 0;

  std::vector<ChannelRuns> runs(static_cast<std::size_t>(q));
  for (int c = 0; c < q; ++c) {
    edge_pixels_ += edges.pixels[static_cast<std::size_t>(c)].size();
    runs[static_cast<std::size_t>(c)] = runs_of(edges.pixels[static_cast<std::size_t>(c)], channels_.lines(c).x_major);
  }
  const Disk disk(settings.truncation, unit_);
  const Fixed lambda = static_cast<Fixed>(std::min<long>(std::lround(settings.direction_cost * unit_), disk.cap));

  // Per band of kBandRows rows: the distances of every channel (rows in parallel), then their
  // prefix sums (channels in parallel; each row continues the rows above). Two band buffers let
  // the next band's distances be computed while this band's sums are written.
  const std::size_t band_size = static_cast<std::size_t>(q) * kBandRows * static_cast<std::size_t>(width);
  band_.resize(2 * band_size);  // kept from build to build: fresh pages are slow
  auto band_row = [&](int band, int c, int r) {
    return band_.data() + static_cast<std::size_t>(band & 1) * band_size +
           (static_cast<std::size_t>(c) * kBandRows + static_cast<std::size_t>(r)) * static_cast<std::size_t>(width);
  };
  const int bands = (height + kBandRows - 1) / kBandRows;
  auto distances = [&](int band) {
    const int y0 = band * kBandRows, rows = std::min(kBandRows, height - y0);
    tbb::parallel_for(tbb::blocked_range<int>(0, rows), [&](const tbb::blocked_range<int>& range) {
      std::vector<Fixed*> planes(static_cast<std::size_t>(q));
      for (int r = range.begin(); r < range.end(); ++r) {
        for (int c = 0; c < q; ++c) planes[static_cast<std::size_t>(c)] = band_row(band, c, r);
        distance_row(runs, disk, y0 + r, width, lambda, planes.data());
      }
    });
  };
  auto prefix_sums = [&](int band) {
    const int y0 = band * kBandRows, rows = std::min(kBandRows, height - y0);
    tbb::parallel_for(tbb::blocked_range<int>(0, q), [&](const tbb::blocked_range<int>& range) {
      std::vector<Fixed> columns;
      for (int c = range.begin(); c < range.end(); ++c) {
        const ChannelLines& lines = channels_.lines(c);
        Prefix* plane = prefix_.data() + static_cast<std::size_t>(c) * plane_size_ + stride_ + 1;
        if (lines.x_major) {
          if (rows == kBandRows) {
            prefix_band_x_major<kBandRows>(lines, band_row(band, c, 0), static_cast<std::size_t>(width), columns, plane, stride_, y0, width);
          } else {  // the last, partial band: one row at a time
            for (int r = 0; r < rows; ++r) {
              prefix_band_x_major<1>(lines, band_row(band, c, r), static_cast<std::size_t>(width), columns, plane, stride_, y0 + r, width);
            }
          }
          continue;
        }
        for (int r = 0; r < rows; ++r) {
          const int y = y0 + r;
          Prefix* out = plane + static_cast<std::ptrdiff_t>(y) * stride_;
          prefix_row(band_row(band, c, r), out - stride_, out, width, lines.sign * lines.back[static_cast<std::size_t>(y)]);
        }
      }
    });
  };
  distances(0);
  for (int band = 0; band < bands; ++band) {
    if (band + 1 < bands) {
      tbb::parallel_invoke([&] { prefix_sums(band); }, [&] { distances(band + 1); });
    } else {
      prefix_sums(band);
    }
  }
}

std::uint32_t DirectionalField::cost_at(int c, int x, int y) const {
  const cv::Point prev = channels_.lines(c).previous({x, y}, size_.width);
  return static_cast<Prefix>(prefix(c, x, y) - prefix(c, prev.x, prev.y));
}

std::uint32_t DirectionalField::line_sum(int c, cv::Point start, int n) const {
  const ChannelLines& lines = channels_.lines(c);
  const cv::Point end = lines.advance(start, n, size_.width);
  const cv::Point before = lines.previous(start, size_.width);
  return static_cast<Prefix>(prefix(c, end.x, end.y) - prefix(c, before.x, before.y));
}

}  // namespace vp::fdcm
