#include "rotation_index.hpp"

#include <flann/flann.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vp/error.hpp>

namespace vp::pose {

double geodesic_degrees(const Rotation& a, const Rotation& b) {
  const double c = std::clamp(((a.transpose() * b).trace() - 1) / 2, -1.0, 1.0);
  return std::acos(c) * 180 / M_PI;
}

double chordal_to_degrees(double chordal) {
  return 2 * std::asin(std::clamp(chordal / (2 * std::sqrt(2.0)), 0.0, 1.0)) * 180 / M_PI;
}

struct RotationIndex::Flann {
  std::vector<float> data;  // row-major, 9 per rotation; FLANN's matrix views it
  flann::Matrix<float> matrix;
  flann::Index<flann::L2<float>> index;

  explicit Flann(std::vector<float> rows)
      : data(std::move(rows)),
        matrix(data.data(), data.size() / 9, 9),
        index(matrix, flann::KDTreeSingleIndexParams(8)) {
    index.buildIndex();
  }
};

RotationIndex::RotationIndex(const std::vector<Rotation>& rotations) {
  if (rotations.empty()) throw Error("pose: no poses to index");
  std::vector<float> rows;
  rows.reserve(rotations.size() * 9);
  for (const Rotation& r : rotations) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) rows.push_back(static_cast<float>(r(i, j)));
    }
  }
  size_ = static_cast<int>(rotations.size());
  flann_ = std::make_unique<Flann>(std::move(rows));
}

RotationIndex::~RotationIndex() = default;

std::vector<Neighbour> RotationIndex::nearest(const Rotation& r, int k) const {
  k = std::clamp(k, 0, size_);
  if (k == 0) return {};
  float query[9];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) query[3 * i + j] = static_cast<float>(r(i, j));
  }
  std::vector<int> indices(static_cast<std::size_t>(k));
  std::vector<float> squared(static_cast<std::size_t>(k));
  flann::Matrix<float> q(query, 1, 9);
  flann::Matrix<int> found(indices.data(), 1, static_cast<std::size_t>(k));
  flann::Matrix<float> distances(squared.data(), 1, static_cast<std::size_t>(k));
  flann::SearchParams params(flann::FLANN_CHECKS_UNLIMITED);
  params.sorted = true;
  flann_->index.knnSearch(q, found, distances, static_cast<std::size_t>(k), params);
  std::vector<Neighbour> out;
  out.reserve(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) {
    const double chordal = std::sqrt(std::max(0.0f, squared[static_cast<std::size_t>(i)]));
    out.push_back({indices[static_cast<std::size_t>(i)], chordal_to_degrees(chordal)});
  }
  return out;
}

}  // namespace vp::pose
