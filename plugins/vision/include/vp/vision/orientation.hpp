#pragma once
// Edge orientations: the angle of an edge's tangent in image coordinates (x right, y down),
// folded into [0, π) because an edge has no direction, only an orientation.
#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>

namespace vp::vision {

inline float fold_orientation(float radians) {
  constexpr float pi = std::numbers::pi_v<float>;
  float a = std::fmod(radians, pi);
  if (a < 0) a += pi;
  return a >= pi ? 0.0F : a;  // fmod can round up to π itself
}

// The tangent of an edge whose intensity gradient is (gx, gy): the gradient turned by 90°.
inline float tangent_from_gradient(float gx, float gy) {
  return fold_orientation(std::atan2(gy, gx) + std::numbers::pi_v<float> / 2);
}

// A fully saturated BGR colour whose hue walks once around the colour wheel over [0, π); white
// for what is not a number.
inline cv::Vec3b orientation_colour(float radians) {
  if (!std::isfinite(radians)) return {255, 255, 255};
  float h = fold_orientation(radians) / std::numbers::pi_v<float> * 6.0F;  // sector 0..6
  int sector = static_cast<int>(h);
  float f = h - static_cast<float>(sector);
  auto up = static_cast<uchar>(255.0F * f), down = static_cast<uchar>(255.0F * (1.0F - f));
  switch (sector % 6) {  // BGR
    case 0: return {0, up, 255};
    case 1: return {0, 255, down};
    case 2: return {up, 255, 0};
    case 3: return {255, down, 0};
    case 4: return {255, 0, up};
    default: return {down, 0, 255};
  }
}

}  // namespace vp::vision
