#include "part_shape.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vp/error.hpp>

#include "line_art.hpp"
#include "principal_axis.hpp"
#include "ray_cast.hpp"

namespace vp::detect {

namespace {

// The filled region of the largest closed curve the contour pixels draw (a pixel's gap closed).
cv::Mat largest_enclosed_region(const std::vector<cv::Point>& contour, cv::Size size) {
  cv::Mat drawn(size, CV_8U, cv::Scalar(0));
  for (const cv::Point& p : contour) drawn.at<uchar>(p) = 255;
  cv::dilate(drawn, drawn, cv::Mat());
  std::vector<std::vector<cv::Point>> curves;
  cv::findContours(drawn, curves, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  cv::Mat region(size, CV_8U, cv::Scalar(0));
  if (curves.empty()) return region;
  const auto largest = std::max_element(curves.begin(), curves.end(), [](const auto& a, const auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  cv::drawContours(region, curves, static_cast<int>(largest - curves.begin()), cv::Scalar(255), cv::FILLED);
  return region;
}

OrientedPoints edge_points_in(const EdgeMap& edges, const cv::Mat& region) {
  OrientedPoints out;
  for (int y = 0; y < edges.edges.rows; ++y) {
    const uchar* e = edges.edges.ptr<uchar>(y);
    const uchar* r = region.ptr<uchar>(y);
    const float* o = edges.orientation.ptr<float>(y);
    for (int x = 0; x < edges.edges.cols; ++x) {
      if (e[x] != 0 && r[x] != 0) {
        out.points.emplace_back(static_cast<float>(x), static_cast<float>(y));
        out.orientations.push_back(o[x]);
      }
    }
  }
  return out;
}

}  // namespace

PartShape part_shape(const EdgeMap& edges, const Contour& outer, double min_area) {
  if (std::string problem = edge_map_problem(edges); !problem.empty()) throw Error(problem);
  if (std::string problem = contour_problem(outer); !problem.empty()) throw Error(problem);
  if (outer.size != edges.edges.size()) throw Error("the contour and the edge map are not of one image");
  PartShape shape;
  shape.size = edges.edges.size();
  shape.mask = largest_enclosed_region(outer.points, shape.size);
  const double area = cv::countNonZero(shape.mask);
  if (area < min_area) {
    throw Error("no closed outline: the contour encloses " + std::to_string(static_cast<int>(area)) +
                " pixels at most (at least " + std::to_string(static_cast<int>(min_area)) + " needed)");
  }
  // The outline: the contour's pixels on the region's border (the region holds them grown by a
  // pixel, so they lie one pixel inside its edge).
  cv::Mat inner, border;
  cv::erode(shape.mask, inner, cv::Mat(), {-1, -1}, 2);
  border = shape.mask & ~inner;
  for (std::size_t i = 0; i < outer.points.size(); ++i) {
    if (border.at<uchar>(outer.points[i]) != 0) {
      shape.outline.points.emplace_back(static_cast<float>(outer.points[i].x), static_cast<float>(outer.points[i].y));
      shape.outline.orientations.push_back(outer.orientations[i]);
    }
  }
  if (shape.outline.size() < 8) throw Error("no closed outline: the region's border holds fewer than 8 contour pixels");
  cv::Mat grown;
  cv::dilate(shape.mask, grown, cv::Mat());
  shape.edges = edge_points_in(edges, grown);

  std::vector<cv::Point> integer(shape.outline.points.begin(), shape.outline.points.end());
  const shape::PrincipalAxis axis = shape::fit_principal_axis(integer);
  shape.centre = axis.centre;
  shape.angle = axis.angle;
  shape.ambiguous_axis = axis.ambiguous;
  double sum = 0;
  for (const cv::Point2f& p : shape.outline.points) {
    const double dx = p.x - axis.centre.x, dy = p.y - axis.centre.y;
    sum += dx * dx + dy * dy;
  }
  shape.spread = std::max(1.0, std::sqrt(sum / static_cast<double>(shape.outline.size())));
  return shape;
}

void add_inner_edges(PartShape& shape, const cv::Mat& image) {
  if (image.empty() || image.size() != shape.size || image.depth() != CV_8U) return;
  cv::Mat gray;
  if (image.channels() == 3) {
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 1) {
    gray = image;
  } else {
    return;
  }
  // Well inside the region: its outline's own gradient is not the faces'.
  cv::Mat inside;
  cv::erode(shape.mask, inside, cv::Mat(), {-1, -1}, 3);
  const cv::Rect box = cv::boundingRect(inside);
  if (box.area() == 0) return;
  const cv::Rect grown = (box + cv::Size(8, 8) - cv::Point(4, 4)) & cv::Rect({0, 0}, gray.size());
  cv::Mat blurred, gx, gy, magnitude;
  cv::GaussianBlur(gray(grown), blurred, {0, 0}, 1.0);
  cv::Sobel(blurred, gx, CV_32F, 1, 0, 3);
  cv::Sobel(blurred, gy, CV_32F, 0, 1, 3);
  cv::magnitude(gx, gy, magnitude);
  std::vector<float> values;
  for (int y = 0; y < grown.height; ++y) {
    const uchar* in = inside.ptr<uchar>(y + grown.y) + grown.x;
    const float* m = magnitude.ptr<float>(y);
    for (int x = 0; x < grown.width; ++x) {
      if (in[x] != 0) values.push_back(m[x]);
    }
  }
  if (values.size() < 100) return;
  // The faces are mostly flat: the median is their noise; a crease stands well above it.
  auto at = [&](double share) {
    auto k = values.begin() + static_cast<std::ptrdiff_t>(share * static_cast<double>(values.size() - 1));
    std::nth_element(values.begin(), k, values.end());
    return static_cast<double>(*k);
  };
  const double noise = at(0.5), high = std::max(at(0.95), 4.0 * noise + 8.0);
  cv::Mat found;
  cv::Canny(blurred, found, 0.4 * high, high, 3, true);
  cv::Mat known(shape.size, CV_8U, cv::Scalar(0));
  for (const cv::Point2f& p : shape.edges.points) known.at<uchar>(cv::Point(p)) = 255;
  cv::dilate(known, known, cv::Mat());  // an edge found again a pixel off is the same edge
  for (int y = 0; y < grown.height; ++y) {
    const uchar* f = found.ptr<uchar>(y);
    const uchar* in = inside.ptr<uchar>(y + grown.y) + grown.x;
    const uchar* k = known.ptr<uchar>(y + grown.y) + grown.x;
    for (int x = 0; x < grown.width; ++x) {
      if (f[x] == 0 || in[x] == 0 || k[x] != 0) continue;
      double tangent = std::atan2(gy.at<float>(y, x), gx.at<float>(y, x)) + M_PI / 2;
      tangent = std::fmod(tangent + 2 * M_PI, M_PI);
      shape.edges.points.emplace_back(static_cast<float>(x + grown.x), static_cast<float>(y + grown.y));
      shape.edges.orientations.push_back(static_cast<float>(tangent >= M_PI ? 0.0 : tangent));
    }
  }
}

PartShape drawing_shape(const cv::Mat& gray, int ink_threshold) {
  edges::LineArtSettings settings;
  settings.polarity = edges::Polarity::dark_lines;
  settings.threshold = ink_threshold;
  const EdgeMap lines = edges::line_art_edges(gray, settings).map;
  Contour outer;
  outer.size = lines.edges.size();
  outer.points = contour::outer_contour_points(lines.edges, {});
  for (const cv::Point& p : outer.points) outer.orientations.push_back(lines.orientation.at<float>(p));
  if (outer.points.empty()) throw Error("the drawing has no lines darker than " + std::to_string(ink_threshold));
  return part_shape(lines, outer);
}

}  // namespace vp::detect
