#pragma once
// Nearest poses by rotation (paper 000, Algorithm 1, line 11), through FLANN. Poses are compared
// by their rotation matrices, not by their angles: raw (θ, φ, ψ) differences break across the
// 360° seam of θ and ψ, and at the poles, where every θ is the same camera. The chordal distance
// ‖R1 − R2‖_F = 2√2 · sin(angle/2) grows with the geodesic angle between the rotations, so a
// Euclidean k-nearest search over the 9 numbers of each matrix finds the k geodesically nearest
// poses exactly (FLANN's single k-d tree, searched exhaustively).
#include <Eigen/Core>
#include <memory>
#include <vector>

namespace vp::pose {

using Rotation = Eigen::Matrix3d;

// The angle of R1ᵀR2, degrees in [0, 180].
double geodesic_degrees(const Rotation& a, const Rotation& b);

// The geodesic angle that a chordal distance stands for, degrees.
double chordal_to_degrees(double chordal);

struct Neighbour {
  int index = -1;
  double degrees = 0;  // geodesic angle to the query rotation
};

class RotationIndex {
 public:
  // Throws vp::Error when `rotations` is empty.
  explicit RotationIndex(const std::vector<Rotation>& rotations);
  ~RotationIndex();
  RotationIndex(const RotationIndex&) = delete;
  RotationIndex& operator=(const RotationIndex&) = delete;

  // The k rotations nearest to `r` (fewer when there are fewer), nearest first.
  [[nodiscard]] std::vector<Neighbour> nearest(const Rotation& r, int k) const;
  [[nodiscard]] int size() const { return size_; }

 private:
  struct Flann;
  std::unique_ptr<Flann> flann_;
  int size_ = 0;
};

}  // namespace vp::pose
