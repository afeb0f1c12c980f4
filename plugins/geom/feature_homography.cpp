#include "feature_homography.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <vp/error.hpp>

#include "homography_checks.hpp"

namespace vp::geom {

namespace {

cv::Ptr<cv::Feature2D> detector_for(const FeatureSettings& s) {
  switch (s.features) {
    case Features::orb: return cv::ORB::create(s.max_features);
    case Features::sift: return cv::SIFT::create(s.max_features);
    case Features::akaze: break;
  }
  return cv::AKAZE::create();
}

const char* name_of(Features f) {
  switch (f) {
    case Features::orb: return "orb";
    case Features::sift: return "sift";
    case Features::akaze: break;
  }
  return "akaze";
}

}  // namespace

ImageFeatures detect_features(const cv::Mat& image, const FeatureSettings& settings) {
  if (image.empty()) throw Error("feature homography: empty image");
  cv::Mat grey = image;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  if (image.channels() == 4) cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  if (grey.depth() != CV_8U) throw Error("feature homography: the image must be 8-bit");
  ImageFeatures out;
  out.size = grey.size();
  detector_for(settings)->detectAndCompute(grey, cv::noArray(), out.keypoints, out.descriptors);
  return out;
}

Homography feature_homography(const ImageFeatures& from, const ImageFeatures& to, const FeatureSettings& settings) {
  Homography h;
  h.from_size = from.size;
  h.to_size = to.size;
  h.method =
      std::string(name_of(settings.features)) + (settings.estimator == Estimator::magsac ? "+magsac" : "+ransac");
  std::vector<cv::Point2f> src, dst;
  if (!from.descriptors.empty() && !to.descriptors.empty()) {
    const int norm = settings.features == Features::sift ? cv::NORM_L2 : cv::NORM_HAMMING;
    std::vector<std::vector<cv::DMatch>> pairs;
    cv::BFMatcher(norm).knnMatch(from.descriptors, to.descriptors, pairs, 2);
    for (const auto& p : pairs) {
      if (p.size() == 2 && p[0].distance <= settings.ratio * p[1].distance) {
        src.push_back(from.keypoints[static_cast<std::size_t>(p[0].queryIdx)].pt);
        dst.push_back(to.keypoints[static_cast<std::size_t>(p[0].trainIdx)].pt);
      }
    }
  }
  h.matches = static_cast<int>(src.size());
  const std::string counts = std::to_string(from.keypoints.size()) + " and " + std::to_string(to.keypoints.size()) +
                             " features, " + std::to_string(src.size()) + " matches";
  if (h.matches < std::max(4, settings.min_inliers))
    throw Error("feature homography: too few matches (" + counts + ", min_inliers " +
                std::to_string(settings.min_inliers) + ")");
  std::vector<std::uint8_t> inlier;
  const int method = settings.estimator == Estimator::magsac ? cv::USAC_MAGSAC : cv::RANSAC;
  cv::Mat H = cv::findHomography(src, dst, method, settings.reprojection, inlier, 10000, 0.999);
  h.inliers = static_cast<int>(std::count(inlier.begin(), inlier.end(), 1));
  if (H.empty() || h.inliers < settings.min_inliers)
    throw Error("feature homography: only " + std::to_string(h.inliers) + " inliers (" + counts + ", min_inliers " +
                std::to_string(settings.min_inliers) + ")");
  // Least squares and Levenberg-Marquardt over the inliers, then again over those within half
  // the threshold of that fit: the estimator's inliers still hold matches a pixel or two off.
  h.H = cv::Matx33d(H);
  auto error_of = [&](std::size_t i) { return cv::norm(apply(h, src[i]) - cv::Point2d(dst[i])); };  // under h.H
  for (const double threshold : {settings.reprojection, settings.reprojection / 2}) {
    std::vector<cv::Point2f> fit_src, fit_dst;
    for (std::size_t i = 0; i < src.size(); ++i) {
      if (error_of(i) <= threshold) fit_src.push_back(src[i]), fit_dst.push_back(dst[i]);
    }
    if (static_cast<int>(fit_src.size()) < settings.min_inliers) break;
    const cv::Mat refined = cv::findHomography(fit_src, fit_dst, 0);
    if (refined.empty()) break;
    h.H = cv::Matx33d(refined);
  }
  h.H = h.H * (1.0 / h.H(2, 2));
  h.inliers = 0;  // of the refined H
  for (std::size_t i = 0; i < src.size(); ++i) h.inliers += error_of(i) <= settings.reprojection;
  if (std::string defect = homography_defect(h.H, cv::Rect2d(0, 0, from.size.width, from.size.height)); !defect.empty())
    throw Error("feature homography: " + defect + " (" + counts + ", " + std::to_string(h.inliers) + " inliers)");
  return h;
}

}  // namespace vp::geom
