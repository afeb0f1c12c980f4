#include "region_term.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>

namespace vp::pose {

RegionTerm::RegionTerm(const cv::Mat& image, const cv::Mat& mask, const cv::Rect2d& full_box, int side) {
  const cv::Size size = mask.empty() ? image.size() : mask.size();
  scale_ = side > 0 ? side / std::max(full_box.width, full_box.height) : 1.0;
  const cv::Size scaled(std::max(1, static_cast<int>(std::lround(size.width * scale_))),
                        std::max(1, static_cast<int>(std::lround(size.height * scale_))));
  const cv::Rect2d box(full_box.x * scale_, full_box.y * scale_, full_box.width * scale_, full_box.height * scale_);
  const double grow = 0.25 * std::max(box.width, box.height);
  area_ = cv::Rect(cv::Point(static_cast<int>(std::floor(box.x - grow)), static_cast<int>(std::floor(box.y - grow))),
                   cv::Point(static_cast<int>(std::ceil(box.x + box.width + grow)),
                             static_cast<int>(std::ceil(box.y + box.height + grow)))) &
          cv::Rect({0, 0}, scaled);
  if (!mask.empty()) {
    cv::Mat small;
    cv::resize(mask, small, scaled, 0, 0, cv::INTER_AREA);
    mask_ = small(area_) > 127;
    mask_ /= 255;
    return;
  }
  cv::Mat small = image;
  if (scaled != image.size()) cv::resize(image, small, scaled, 0, 0, cv::INTER_AREA);
  bins_.create(area_.size(), CV_16U);
  const cv::Mat part = small(area_);
  constexpr int kShift = 5;  // 256 levels / 8
  for (int y = 0; y < part.rows; ++y) {
    auto* out = bins_.ptr<std::uint16_t>(y);
    if (part.channels() == 3) {
      const auto* p = part.ptr<cv::Vec3b>(y);
      for (int x = 0; x < part.cols; ++x) {
        out[x] = static_cast<std::uint16_t>(((p[x][0] >> kShift) * kLevels + (p[x][1] >> kShift)) * kLevels +
                                            (p[x][2] >> kShift));
      }
    } else {
      const auto* p = part.ptr<std::uint8_t>(y);
      for (int x = 0; x < part.cols; ++x) out[x] = static_cast<std::uint16_t>(p[x] >> (kShift - 3));  // 64 greys
    }
  }
}

double RegionTerm::cost(const std::vector<cv::Point>& polygon) const {
  if (area_.empty() || polygon.size() < 3) return 1.0;
  cv::Mat inside(area_.size(), CV_8U, cv::Scalar(0));
  std::vector<cv::Point> shifted;
  shifted.reserve(polygon.size());
  for (const cv::Point& p : polygon) {
    shifted.emplace_back(static_cast<int>(std::lround(p.x * scale_)) - area_.x,
                         static_cast<int>(std::lround(p.y * scale_)) - area_.y);
  }
  cv::fillPoly(inside, std::vector<std::vector<cv::Point>>{shifted}, cv::Scalar(1));
  return mask_.empty() ? colour_overlap(inside) : mask_misfit(inside);
}

double RegionTerm::mask_misfit(const cv::Mat& inside) const {
  double both = 0, either = 0;
  for (int y = 0; y < inside.rows; ++y) {
    const auto* a = inside.ptr<std::uint8_t>(y);
    const auto* b = mask_.ptr<std::uint8_t>(y);
    for (int x = 0; x < inside.cols; ++x) {
      both += a[x] & b[x];
      either += a[x] | b[x];
    }
  }
  return either > 0 ? 1.0 - both / either : 1.0;
}

double RegionTerm::colour_overlap(const cv::Mat& inside) const {
  std::array<std::uint32_t, kLevels * kLevels * kLevels> in{}, out{};
  double n_in = 0, n_out = 0;
  for (int y = 0; y < area_.height; ++y) {
    const auto* b = bins_.ptr<std::uint16_t>(y);
    const auto* m = inside.ptr<std::uint8_t>(y);
    for (int x = 0; x < area_.width; ++x) {
      if (m[x] != 0) {
        in[b[x]] += 1;
        n_in += 1;
      } else {
        out[b[x]] += 1;
        n_out += 1;
      }
    }
  }
  if (n_in == 0 || n_out == 0) return 1.0;
  double coefficient = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    coefficient += std::sqrt(static_cast<double>(in[i]) * static_cast<double>(out[i]));
  }
  return coefficient / std::sqrt(n_in * n_out);
}

}  // namespace vp::pose
