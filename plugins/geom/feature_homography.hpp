#pragma once
// The homography of a textured object or a planar scene from local features (OpenCV's AKAZE, ORB
// or SIFT), matched with Lowe's ratio test and estimated robustly (MAGSAC or RANSAC), then
// refined on the inliers.
#include <opencv2/core.hpp>
#include <string>
#include <vector>
#include <vp/vision/homography.hpp>

namespace vp::geom {

enum class Features { akaze, orb, sift };
enum class Estimator { magsac, ransac };

struct FeatureSettings {
  Features features = Features::akaze;
  Estimator estimator = Estimator::magsac;
  int max_features = 4000;    // per image (ORB and SIFT keep the strongest; AKAZE keeps all)
  double ratio = 0.8;         // nearest over second-nearest descriptor distance, at most
  double reprojection = 3.0;  // pixels: a correspondence this close under H is an inlier
  int min_inliers = 12;
};

struct ImageFeatures {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  cv::Size size;
};

// Features of an 8-bit image (colour is turned grey first).
ImageFeatures detect_features(const cv::Mat& image, const FeatureSettings& settings);

// H from `from`'s pixels onto `to`'s. Throws vp::Error when fewer than min_inliers agree or the
// estimate mirrors the image or puts its horizon through it.
Homography feature_homography(const ImageFeatures& from, const ImageFeatures& to, const FeatureSettings& settings);

}  // namespace vp::geom
