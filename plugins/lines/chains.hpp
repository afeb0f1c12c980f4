#pragma once
// Chains of 8-connected edge pixels: the first step of line fitting. Every edge pixel lands in
// exactly one chain; a junction ends the chain that reaches it first and its other branches
// become chains of their own.
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace vp::lines {

struct Chains {
  std::vector<cv::Point> points;  // all chains, one after the other, each in walking order
  std::vector<int> starts;        // chain c is points[starts[c], starts[c + 1]); size = chains + 1

  [[nodiscard]] int size() const { return static_cast<int>(starts.size()) - 1; }
};

// Walks the nonzero pixels of `edges` (CV_8UC1) into chains. Seeds are taken in row-major order
// and walked both ways, so an open curve comes out as one chain whichever pixel seeds it. Each
// step prefers a 4-neighbour to a diagonal one (a staircase's corner pixels stay in the chain
// instead of being stepped over) and, within each kind, the smallest turn from the previous step.
// O(pixels); deterministic.
Chains trace_chains(const cv::Mat& edges);

// The same into `out`, with `state` as scratch (a bordered copy of the image): buffers that keep
// their capacity from call to call.
void trace_chains(const cv::Mat& edges, Chains& out, std::vector<std::uint8_t>& state);

}  // namespace vp::lines
