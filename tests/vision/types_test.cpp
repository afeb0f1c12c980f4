// vp.EdgeMap and vp.Contour: their JSON, their drawings, and the checks stages run on them.
#include <gtest/gtest.h>

#include <numbers>
#include <vp/json.hpp>
#include <vp/vision/contour.hpp>
#include <vp/vision/edge_map.hpp>

namespace vp {
namespace {

TEST(VisionTypes, EdgeMapDrawsItsEdgesColouredByOrientation) {
  EdgeMap e{cv::Mat::zeros(10, 20, CV_8U), cv::Mat::zeros(10, 20, CV_32F), "a.png", ""};
  e.edges.at<uchar>(2, 3) = 255;
  e.edges.at<uchar>(5, 6) = 255;
  e.orientation.at<float>(5, 6) = std::numbers::pi_v<float> / 2;
  cv::Mat drawing;
  to_image(e, drawing);
  ASSERT_EQ(drawing.type(), CV_8UC3);
  EXPECT_EQ(cv::countNonZero(drawing.reshape(1)), 3) << "two pixels and nothing else";
  EXPECT_EQ(drawing.at<cv::Vec3b>(2, 3), cv::Vec3b(0, 0, 255)) << "0: red";
  EXPECT_EQ(drawing.at<cv::Vec3b>(5, 6), cv::Vec3b(255, 255, 0)) << "pi/2: half way round the wheel, cyan";
  JsonText json;
  to_json(e, json);
  EXPECT_EQ(json.str(), R"({"width":20,"height":10,"edge_pixels":2,"path":"a.png"})");
}

TEST(VisionTypes, MalformedValuesAreNamedNotDrawn) {
  EdgeMap e{cv::Mat::zeros(10, 20, CV_8U), cv::Mat::zeros(10, 21, CV_32F), "", ""};
  EXPECT_NE(edge_map_problem(e), "");
  cv::Mat drawing;
  EXPECT_THROW(to_image(e, drawing), Error);
  Contour c{{{1, 1}, {30, 1}}, {0.0F, 0.0F}, {20, 10}, "", ""};
  EXPECT_NE(contour_problem(c).find("outside"), std::string::npos);
  EXPECT_THROW(to_image(c, drawing), Error);
  c.points.pop_back();
  EXPECT_NE(contour_problem(c).find("orientation"), std::string::npos);
  c.orientations.pop_back();
  EXPECT_EQ(contour_problem(c), "");
  c.orientations[0] = NAN;
  EXPECT_NE(contour_problem(c).find("finite"), std::string::npos);
  EdgeMap nan{cv::Mat::zeros(4, 4, CV_8U), cv::Mat(4, 4, CV_32F, cv::Scalar(NAN)), "", ""};
  EXPECT_NE(edge_map_problem(nan).find("finite"), std::string::npos);
  EXPECT_EQ(vision::orientation_colour(NAN), cv::Vec3b(255, 255, 255));
}

TEST(VisionTypes, OrientationsFoldIntoAHalfTurn) {
  constexpr float pi = std::numbers::pi_v<float>;
  EXPECT_FLOAT_EQ(vision::fold_orientation(pi + 0.25F), 0.25F);
  EXPECT_FLOAT_EQ(vision::fold_orientation(-0.25F), pi - 0.25F);
  EXPECT_GE(vision::fold_orientation(-1e-9F), 0.0F);
  EXPECT_LT(vision::fold_orientation(-1e-9F), pi);
  EXPECT_FLOAT_EQ(vision::tangent_from_gradient(1, 0), pi / 2) << "a gradient along x: the edge runs along y";
  EXPECT_NEAR(vision::tangent_from_gradient(0, 1), 0.0F, 1e-6) << "a gradient along y: the edge runs along x";
}

}  // namespace
}  // namespace vp
