#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vp/vp.hpp>

namespace vp {
namespace {

TEST(JsonText, KeepsKeyOrderAndEscapes) {
  JsonText j;
  j.begin_object();
  j.field("z", "a\"b\n");
  j.field("a", 1);
  j.key("list");
  j.begin_array();
  j.value(true);
  j.null();
  j.end_array();
  j.end_object();
  EXPECT_EQ(j.str(), R"({"z":"a\"b\n","a":1,"list":[true,null]})");
}

TEST(JsonText, IntegralDoublesAreIntegersAndNonFiniteIsNull) {
  JsonText j;
  j.begin_array();
  j.value(240.0);
  j.value(0.5);
  j.value(std::nan(""));
  j.value(-INFINITY);
  j.end_array();
  EXPECT_EQ(j.str(), "[240,0.5,null,null]");
}

TEST(JsonText, UnbalancedUseThrows) {
  JsonText j;
  j.begin_object();
  EXPECT_THROW(j.value(1), Error) << "a value without a key";
  EXPECT_THROW(j.str(), Error) << "unclosed object";
  EXPECT_THROW(j.end_array(), Error);
}

TEST(JsonText, InvalidUtf8IsReplacedNotThrown) {
  JsonText j;
  j.value(std::string_view("bad \xff byte"));
  EXPECT_NE(j.str().find("bad "), std::string::npos);
}

TEST(CoreTypes, ImageDescribesItself) {
  JsonText j;
  to_json(Image{cv::Mat(4, 6, CV_16UC3), "/a.png", "cam0"}, j);
  EXPECT_EQ(j.str(), R"({"width":6,"height":4,"channels":3,"depth":"16U","path":"/a.png","view":"cam0"})");
}

}  // namespace
}  // namespace vp
