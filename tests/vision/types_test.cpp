// vp.EdgeMap and vp.Contour: their JSON, their drawings, and the checks stages run on them.
#include <gtest/gtest.h>

#include <numbers>
#include <vp/json.hpp>
#include <vp/vision/contour.hpp>
#include <vp/vision/detections.hpp>
#include <vp/vision/edge_map.hpp>
#include <vp/vision/line_set.hpp>
#include <vp/vision/template_set.hpp>
#include <vp/vp.hpp>

namespace vp {
namespace {

TEST(VisionTypes, EdgeMapDrawsItsEdgesColouredByOrientation) {
  EdgeMap e{
      cv::Mat::zeros(10, 20, CV_8U),
      cv::Mat::zeros(10, 20, CV_32F),
  };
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
  EXPECT_EQ(json.str(), R"({"width":20,"height":10,"edge_pixels":2})");
}

TEST(VisionTypes, MalformedValuesAreNamedNotDrawn) {
  EdgeMap e{cv::Mat::zeros(10, 20, CV_8U), cv::Mat::zeros(10, 21, CV_32F)};
  EXPECT_NE(edge_map_problem(e), "");
  cv::Mat drawing;
  EXPECT_THROW(to_image(e, drawing), Error);
  Contour c{{{1, 1}, {30, 1}}, {0.0F, 0.0F}, {20, 10}};
  EXPECT_NE(contour_problem(c).find("outside"), std::string::npos);
  EXPECT_THROW(to_image(c, drawing), Error);
  c.points.pop_back();
  EXPECT_NE(contour_problem(c).find("orientation"), std::string::npos);
  c.orientations.pop_back();
  EXPECT_EQ(contour_problem(c), "");
  c.orientations[0] = NAN;
  EXPECT_NE(contour_problem(c).find("finite"), std::string::npos);
  EdgeMap nan{cv::Mat::zeros(4, 4, CV_8U), cv::Mat(4, 4, CV_32F, cv::Scalar(NAN))};
  EXPECT_NE(edge_map_problem(nan).find("finite"), std::string::npos);
  EXPECT_EQ(vision::orientation_colour(NAN), cv::Vec3b(255, 255, 255));
}

// Every payload type writes itself through the description it carries: no registry, no global.
template <class T>
void expect_writes_itself(const T& value) {
  JsonText direct, through_payload;
  to_json(value, direct);
  write_json(Payload::make(value), through_payload);
  EXPECT_EQ(through_payload.str(), direct.str()) << type_info_of<T>().name;
  EXPECT_EQ(through_payload.str().find("\"type\""), std::string::npos) << type_info_of<T>().name;
  Views<T> one;
  one.add(View{"cam0", ""}, value);
  JsonText set;
  write_json(Payload::make(one), set);
  EXPECT_EQ(set.str(), "[{\"view\":\"cam0\",\"value\":" + direct.str() + "}]") << type_info_of<Views<T>>().name;
}

TEST(VisionTypes, EveryPayloadTypeWritesItsJsonWithoutAGlobal) {
  expect_writes_itself(Image{cv::Mat(3, 4, CV_8UC3)});
  expect_writes_itself(Measurements{}.add("a", 1).add("b", 0.5));
  expect_writes_itself(EdgeMap{cv::Mat::zeros(4, 5, CV_8U), cv::Mat::zeros(4, 5, CV_32F)});
  expect_writes_itself(Contour{{{1, 1}}, {0.5F}, {4, 4}});
  expect_writes_itself(LineSet{{{{0, 0}, {3, 4}}}, {8, 8}});
  Detections found;
  found.size = {40, 30};
  found.detections.push_back(Detection{{2, 3, 10, 12}, 0.05, 0, "bottle", 1, 1, 0, cv::Matx23d::eye()});
  expect_writes_itself(found);
  TemplateSet templates;
  templates.source = "t/";
  templates.templates.push_back(
      LineTemplate{LineSet{{{{0, 0}, {3, 4}}}, {8, 8}}, "t/a.txt", "a", "leg", Viewpoint{10, 20, 0, {}}, {}});
  expect_writes_itself(templates);
}

TEST(VisionTypes, DetectionsDrawTheirBoxesBestOnTop) {
  Detections found;
  found.size = {60, 40};
  found.detections.push_back(Detection{{5, 5, 20, 20}, 0.05, 0, "a", 1, 1, 0, cv::Matx23d::eye()});
  found.detections.push_back(Detection{{30, 10, 20, 20}, 0.10, 0, "a", 1, 1, 0, cv::Matx23d::eye()});
  cv::Mat drawing;
  to_image(found, drawing);
  ASSERT_EQ(drawing.type(), CV_8UC3);
  EXPECT_EQ(drawing.size(), cv::Size(60, 40));
  EXPECT_EQ(drawing.at<cv::Vec3b>(5, 15), cv::Vec3b(60, 230, 60)) << "the best box's top edge, green";
  EXPECT_EQ(drawing.at<cv::Vec3b>(10, 40), cv::Vec3b(0, 140, 255)) << "the other's top edge, orange";
  EXPECT_THROW(to_image(Detections{}, drawing), Error) << "no query size";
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
