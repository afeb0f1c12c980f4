#pragma once
// Camera positions spread evenly over a zone of the sphere about a mesh (paper 000, section IV
// and Fig. 6): azimuth θ ∈ [θ_min, θ_max], elevation φ ∈ [φ_min, φ_max] (the paper's robot reaches
// θ ∈ [0°, 180°], φ ∈ [30°, 90°] with n = 90), each camera looking at the centre.
//
// Fibonacci: the i-th of n points sits at height z = sin φ spread evenly over the zone's heights
// and azimuth stepped by the golden ratio. z ↦ area is linear on a sphere (Archimedes), so equal
// steps of z and an equidistributed azimuth are equal areas: the points are uniform, with no
// clustering at the poles. Icosahedral: the vertices of a subdivided icosahedron that fall in the
// zone (a count the subdivision fixes, not n).
#include <string>
#include <vector>

#include "camera.hpp"

namespace vp::render {

struct SphereZone {
  double theta_min = 0, theta_max = 360;  // azimuth, degrees
  double phi_min = -90, phi_max = 90;     // elevation, degrees
};

enum class SphereSampling { fibonacci, icosahedral };

// `count` viewpoints (Fibonacci; ψ = 0) or the icosahedron's vertices after `count` subdivisions
// (icosahedral: 12, 42, 162, 642, ... over the whole sphere) that lie in the zone. Throws vp::Error
// naming the parameter when the zone is empty or inverted, or when no viewpoint falls in it.
std::vector<Viewpoint> sample_sphere(const SphereZone& zone, int count, SphereSampling sampling);

// The unit vector from the centre to the camera at viewpoint v (z up).
Eigen::Vector3d view_direction(const Viewpoint& v);

}  // namespace vp::render
