// The view sphere drawn as a map (pose_estimate.hpp's to_image).
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "pose_estimate.hpp"

namespace vp::pose {

namespace {

constexpr int kWidth = 720, kHeight = 360, kMargin = 24;

cv::Point2d at(double theta, double phi) {
  const double t = std::fmod(std::fmod(theta, 360.0) + 360.0, 360.0);
  return {kMargin + t / 360.0 * kWidth, kMargin + (1 - std::sin(phi * M_PI / 180)) / 2 * kHeight};
}

}  // namespace

void to_image(const PoseEstimate& p, cv::Mat& out) {
  out = cv::Mat(kHeight + 2 * kMargin, kWidth + 2 * kMargin, CV_8UC3, cv::Scalar(30, 30, 30));
  cv::rectangle(out, cv::Rect(kMargin, kMargin, kWidth, kHeight), cv::Scalar(70, 70, 70));
  for (int phi : {-60, -30, 0, 30, 60}) {
    const int y = static_cast<int>(at(0, phi).y);
    cv::line(out, {kMargin, y}, {kMargin + kWidth, y}, cv::Scalar(55, 55, 55));
  }
  double lowest = 1, highest = 0;
  for (const ViewCost& v : p.sphere) lowest = std::min(lowest, v.cost), highest = std::max(highest, v.cost);
  cv::Mat shade(1, 256, CV_8UC1);
  for (int i = 0; i < 256; ++i) shade.at<uchar>(i) = static_cast<uchar>(i);
  cv::Mat palette;
  cv::applyColorMap(shade, palette, cv::COLORMAP_VIRIDIS);
  for (const ViewCost& v : p.sphere) {
    const double share = highest > lowest ? (v.cost - lowest) / (highest - lowest) : 0;
    const cv::Vec3b colour = palette.at<cv::Vec3b>(static_cast<int>(std::lround(255 * (1 - share))));
    cv::circle(out, at(v.theta, v.phi), 5, cv::Scalar(colour), cv::FILLED, cv::LINE_AA);
  }
  for (const PoseCandidate& c : p.candidates) {
    for (const auto& voter : c.voters) {
      cv::line(out, at(c.theta, c.phi), at(voter[0], voter[1]), cv::Scalar(0, 200, 255), 1, cv::LINE_AA);
    }
    cv::circle(out, at(c.theta, c.phi), 8, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  if (!p.candidates.empty()) {
    const cv::Point2d w = at(p.candidates.front().theta, p.candidates.front().phi);
    cv::drawMarker(out, w, cv::Scalar(60, 60, 255), cv::MARKER_TILTED_CROSS, 18, 2, cv::LINE_AA);
  }
  cv::drawMarker(out, at(p.theta, p.phi), cv::Scalar(60, 255, 60), cv::MARKER_CROSS, 18, 2, cv::LINE_AA);
  char label[200];
  std::snprintf(label, sizeof label,
                "views by coarse cost (yellow: low), candidates ringed with their voters; red: voted, "
                "green: answer %.0f, %.0f, %.0f",
                p.theta, p.phi, p.psi);
  cv::putText(out, label, {kMargin, kMargin - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.36, cv::Scalar(220, 220, 220), 1,
              cv::LINE_AA);
  cv::putText(out, "azimuth 0..360 ->   elevation: sin scale, +90 at the top", {kMargin, kHeight + 2 * kMargin - 8},
              cv::FONT_HERSHEY_SIMPLEX, 0.36, cv::Scalar(160, 160, 160), 1, cv::LINE_AA);
}

}  // namespace vp::pose
