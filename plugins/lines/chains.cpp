#include "chains.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <vp/error.hpp>

namespace vp::lines {

namespace {

// Directions k = 0..7 turn clockwise on screen (y down) from +x in steps of 45°; even k are the
// 4-neighbours. kNone is the "previous step" of a seed.
constexpr int kNone = 8;
constexpr std::array<int, 8> kDx = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr std::array<int, 8> kDy = {0, 1, 1, 1, 0, -1, -1, -1};

// Pixel states in a copy of the image with a one-pixel zero border: no bounds checks in the walk.
// A free pixel is the only state with bit 0 set.
constexpr std::uint8_t kOff = 0, kFree = 1, kTaken = 2;

// For each previous direction and each set of free neighbours (bit k for direction k), the next
// step: 4-neighbours by increasing turn, then diagonals by increasing turn (clockwise first); -1
// when no neighbour is free.
using StepTable = std::array<std::array<std::int8_t, 256>, 9>;

StepTable step_table() {
  StepTable table{};
  for (int d = 0; d <= kNone; ++d) {
    std::array<int, 8> order{};
    for (int i = 0; i < 8; ++i) order[static_cast<std::size_t>(i)] = i;
    auto rank = [d](int n) {
      if (d == kNone) return (n % 2) * 100 + n;  // a seed: E, S, W, N, then the diagonals
      const int cw = (n - d + 8) % 8, turn = std::min(cw, 8 - cw);
      return (n % 2) * 100 + turn * 2 + (cw > 4 ? 1 : 0);
    };
    std::sort(order.begin(), order.end(), [&](int x, int y) { return rank(x) < rank(y); });
    for (int mask = 0; mask < 256; ++mask) {
      std::int8_t next = -1;
      for (int k : order) {
        if ((mask >> k) & 1) {
          next = static_cast<std::int8_t>(k);
          break;
        }
      }
      table[static_cast<std::size_t>(d)][static_cast<std::size_t>(mask)] = next;
    }
  }
  return table;
}

const StepTable& steps() {
  static const StepTable table = step_table();
  return table;
}

// Steps from `p` (already taken, at `at`) while a free neighbour exists, appending the pixels
// taken to `out`; returns the direction of the first step, or -1 when there was none.
int walk(std::uint8_t* state, const std::array<int, 8>& offset, int p, cv::Point at, int previous,
         std::vector<cv::Point>& out) {
  const StepTable& table = steps();
  int first = -1;
  for (;;) {
    unsigned mask = 0;
    for (std::size_t k = 0; k < 8; ++k) mask |= static_cast<unsigned>(state[p + offset[k]] & kFree) << k;
    const int next = table[static_cast<std::size_t>(previous)][mask];
    if (next < 0) return first;
    p += offset[static_cast<std::size_t>(next)];
    at += cv::Point(kDx[static_cast<std::size_t>(next)], kDy[static_cast<std::size_t>(next)]);
    state[p] = kTaken;
    out.push_back(at);
    previous = next;
    if (first < 0) first = next;
  }
}

}  // namespace

void trace_chains(const cv::Mat& edges, Chains& chains, std::vector<std::uint8_t>& state_buffer) {
  if (edges.type() != CV_8UC1) throw Error("line fitting needs an 8-bit, one-channel edge image");
  chains.points.clear();
  chains.starts.assign(1, 0);
  if (edges.empty()) return;
  const int stride = edges.cols + 2, rows = edges.rows + 2;
  state_buffer.assign(static_cast<std::size_t>(stride) * static_cast<std::size_t>(rows), kOff);
  std::uint8_t* state = state_buffer.data();
  std::size_t count = 0;
  for (int y = 0; y < edges.rows; ++y) {
    const uchar* in = edges.ptr<uchar>(y);
    std::uint8_t* out = state + static_cast<std::ptrdiff_t>((y + 1) * stride + 1);
    for (int x = 0; x < edges.cols; ++x) {
      out[x] = in[x] != 0 ? kFree : kOff;
      count += out[x];
    }
  }
  chains.points.reserve(count);
  std::array<int, 8> offset{};
  for (std::size_t k = 0; k < 8; ++k) offset[k] = kDy[k] * stride + kDx[k];
  const int end = stride * (rows - 1);
  constexpr std::uint64_t kFreeBits = 0x0101010101010101ULL;
  for (int seed = stride; seed < end; ++seed) {
    // Skip eight pixels at a time while none is free.
    while (seed + 8 <= end) {
      std::uint64_t word = 0;
      std::memcpy(&word, state + seed, sizeof word);
      if ((word & kFreeBits) != 0) break;
      seed += 8;
    }
    if (seed >= end || state[seed] != kFree) continue;
    state[seed] = kTaken;
    const cv::Point at(seed % stride - 1, seed / stride - 1);
    const auto start = static_cast<std::ptrdiff_t>(chains.points.size());
    chains.points.push_back(at);
    const int first = walk(state, offset, seed, at, kNone, chains.points);
    const auto forward = static_cast<std::ptrdiff_t>(chains.points.size()) - start;  // the seed and the pixels after it
    if (first >= 0) walk(state, offset, seed, at, (first + 4) % 8, chains.points);
    // [seed, forward..., backward...] -> [backward reversed, seed, forward...]
    const auto begin = chains.points.begin() + start;
    std::reverse(begin, chains.points.end());
    std::reverse(chains.points.end() - forward, chains.points.end());
    chains.starts.push_back(static_cast<int>(chains.points.size()));
  }
}

Chains trace_chains(const cv::Mat& edges) {
  Chains chains;
  std::vector<std::uint8_t> state;
  trace_chains(edges, chains, state);
  return chains;
}

}  // namespace vp::lines
