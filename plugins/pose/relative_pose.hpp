#pragma once
// The rotation that takes part 2 to its pose relative to part 1, from their poses matched to one
// manual image (paper 000, section IV). A camera sees part k as R_k (model to camera), so part 2's
// model frame in part 1's is R1ᵀ·R2 — what a robot holding part 1 fixed turns part 2 by from the
// shared initial pose. The paper subtracts the viewpoint angles instead, (θ1 − θ2, φ1 − φ2,
// ψ1 − ψ2): those are that rotation only when the poses differ by a turn about the up axis (equal
// φ and ψ), the one case where viewpoint angles compose like rotations.
#include "pose_estimate.hpp"

namespace vp::pose {

// `tolerance`: degrees within which φ and ψ count as equal.
RelativePose relative_pose(const PoseEstimate& first, const PoseEstimate& second, double tolerance);

}  // namespace vp::pose
