#include "line_drawing.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace vp::render {

namespace {

cv::Vec3f decode_normal(const cv::Vec3b& c) {
  const cv::Vec3f n(c[0] / 127.5f - 1.f, c[1] / 127.5f - 1.f, c[2] / 127.5f - 1.f);
  return n / std::max(1e-6f, static_cast<float>(cv::norm(n)));
}

}  // namespace

cv::Mat line_drawing(const RenderedView& view, const LineStyle& style) {
  const cv::Size size = view.mask.size();
  cv::Mat lines(size, CV_8U, cv::Scalar(0));
  const float cos_crease = static_cast<float>(std::cos(style.crease_degrees * M_PI / 180.0));
  const float jump = static_cast<float>(style.depth_jump);

  // Pixel p against its right and lower neighbours q; a line goes on the nearer surface's pixel.
  auto compare = [&](int py, int px, int qy, int qx) {
    const float dp = view.depth.at<float>(py, px), dq = view.depth.at<float>(qy, qx);
    if ((dp > 0) != (dq > 0)) {
      (dp > 0 ? lines.at<uchar>(py, px) : lines.at<uchar>(qy, qx)) = 255;
      return;
    }
    if (dp == 0) return;
    const bool p_nearer = dp <= dq;
    if (std::abs(dp - dq) > jump * std::min(dp, dq)) {
      (p_nearer ? lines.at<uchar>(py, px) : lines.at<uchar>(qy, qx)) = 255;
      return;
    }
    const cv::Vec3f np = decode_normal(view.normals.at<cv::Vec3b>(py, px));
    const cv::Vec3f nq = decode_normal(view.normals.at<cv::Vec3b>(qy, qx));
    if (np.dot(nq) < cos_crease) (p_nearer ? lines.at<uchar>(py, px) : lines.at<uchar>(qy, qx)) = 255;
  };
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      if (x + 1 < size.width) compare(y, x, y, x + 1);
      if (y + 1 < size.height) compare(y, x, y + 1, x);
    }
  }
  if (style.line_width > 1) {
    const cv::Mat pen = cv::getStructuringElement(cv::MORPH_ELLIPSE, {style.line_width, style.line_width});
    cv::dilate(lines, lines, pen);
  }
  return 255 - lines;
}

}  // namespace vp::render
