#include "photo_style.hpp"

#include <opencv2/imgproc.hpp>

namespace vp::render {

namespace {

cv::Mat background(cv::Size size, const PhotoStyle& style, cv::RNG& rng) {
  const double grey = rng.uniform(130.0, 215.0);  // a table or floor, tinted
  const cv::Scalar base(grey + rng.uniform(-20, 20), grey + rng.uniform(-20, 20), grey + rng.uniform(-20, 20));
  cv::Mat out(size, CV_8UC3, base);
  if (!style.clutter) return out;
  // A gradient, as from a lamp to one side.
  cv::Mat ramp(size, CV_32F);
  const double angle = rng.uniform(0.0, 2 * CV_PI), strength = rng.uniform(0.15, 0.35);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const double u = (std::cos(angle) * x + std::sin(angle) * y) / std::max(size.width, size.height);
      ramp.at<float>(y, x) = static_cast<float>(1.0 - strength * (u + 0.5));
    }
  }
  for (int i = 0; i < style.clutter_shapes; ++i) {
    // Things on a table: of the table's hue, within ±contrast of its brightness.
    const double shift = rng.uniform(-style.contrast, style.contrast);
    const cv::Scalar colour =
        base + cv::Scalar(shift + rng.uniform(-15, 15), shift + rng.uniform(-15, 15), shift + rng.uniform(-15, 15));
    const cv::Point a(rng.uniform(0, size.width), rng.uniform(0, size.height));
    const int extent = rng.uniform(size.width / 20 + 2, size.width / 4 + 3);
    switch (rng.uniform(0, 3)) {
      case 0:
        cv::rectangle(out, a, a + cv::Point(rng.uniform(-extent, extent), rng.uniform(-extent, extent)), colour,
                      cv::FILLED);
        break;
      case 1:
        cv::ellipse(out, a, {extent / 2 + 1, rng.uniform(2, extent / 2 + 3)}, rng.uniform(0, 180), 0, 360, colour,
                    cv::FILLED);
        break;
      default:
        cv::line(out, a, a + cv::Point(rng.uniform(-2 * extent, 2 * extent), rng.uniform(-2 * extent, 2 * extent)),
                 colour, rng.uniform(1, 4));
    }
  }
  cv::GaussianBlur(out, out, {0, 0}, 2.5);  // out of focus behind the part
  cv::Mat lit;
  out.convertTo(lit, CV_32FC3);
  cv::Mat ramp3;
  cv::merge(std::vector<cv::Mat>{ramp, ramp, ramp}, ramp3);
  cv::multiply(lit, ramp3, lit);
  lit.convertTo(out, CV_8UC3);
  return out;
}

}  // namespace

cv::Mat photo(const RenderedView& view, const PhotoStyle& style) {
  cv::RNG rng(style.seed);
  cv::Mat out = background(view.shaded.size(), style, rng);
  // The part over it, its edge softened by a pixel as a lens would.
  cv::Mat alpha;
  view.mask.convertTo(alpha, CV_32F, 1.0 / 255);
  cv::GaussianBlur(alpha, alpha, {3, 3}, 0.7);
  for (int y = 0; y < out.rows; ++y) {
    const float* a = alpha.ptr<float>(y);
    const cv::Vec3b* part = view.shaded.ptr<cv::Vec3b>(y);
    cv::Vec3b* pixel = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < out.cols; ++x) {
      for (int k = 0; k < 3; ++k) {
        pixel[x][k] = cv::saturate_cast<uchar>(a[x] * part[x][k] + (1 - a[x]) * pixel[x][k]);
      }
    }
  }
  if (style.noise > 0) {
    cv::Mat noise(out.size(), CV_16SC3);
    rng.fill(noise, cv::RNG::NORMAL, 0, style.noise);
    cv::Mat sum;
    out.convertTo(sum, CV_16SC3);
    sum += noise;
    sum.convertTo(out, CV_8UC3);
  }
  return out;
}

}  // namespace vp::render
