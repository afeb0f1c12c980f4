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
  to_json(Image{cv::Mat(4, 6, CV_16UC3)}, j);
  EXPECT_EQ(j.str(), R"({"width":6,"height":4,"channels":3,"depth":"16U"})");
}

// A payload carries its type's writer: no registry, no global, is needed to write it.
TEST(Payloads, WriteThemselvesWithoutARegistry) {
  JsonText j;
  j.begin_array();
  write_json(Payload::make(Image{cv::Mat(2, 3, CV_8UC1)}), j);
  write_json(Payload::make(Measurements{}.add("v", 1.5)), j);
  write_json(Payload{}, j);
  j.end_array();
  EXPECT_EQ(j.str(), R"([{"width":3,"height":2,"channels":1,"depth":"8U"},{"v":1.5},null])");
}

TEST(Payloads, ViewsHoldOneValuePerViewInOrder) {
  Views<Measurements> set;
  set.add(View{"cam0", "/a/cam0.png"}, Measurements{}.add("v", 1));
  set.add(View{"cam1", "/a/cam1.png"}, Measurements{}.add("v", 2));
  EXPECT_STREQ(type_info_of<Views<Measurements>>().name, "vp.Views<vp.Measurements>");
  EXPECT_EQ(type_info_of<Views<Measurements>>().element, &type_info_of<Measurements>());
  EXPECT_THROW(set.add(View{"cam2", ""}, Payload::make(Image{})), Error) << "a view of another type";
  std::vector<std::string> seen;
  for (auto [view, value] : set) seen.push_back(view.name + "=" + std::to_string(value.values[0].second));
  EXPECT_EQ(seen, (std::vector<std::string>{"cam0=1.000000", "cam1=2.000000"}));
  JsonText j;
  write_json(Payload::make(set), j);
  EXPECT_EQ(j.str(), R"([{"view":"cam0","value":{"v":1}},{"view":"cam1","value":{"v":2}}])");
}

TEST(Payloads, TheEngineGathersViewsOfAnyTypeThroughItsDescription) {
  const TypeInfo& info = type_info_of<Measurements>();
  Payload gathered = info.collect({View{"a", ""}, View{"b", ""}}, {Payload::make(Measurements{}.add("v", 1)),
                                                                   Payload::make(Measurements{}.add("v", 2))});
  const Views<Measurements>* set = gathered.get<Views<Measurements>>();
  ASSERT_NE(set, nullptr);
  EXPECT_EQ(set->size(), 2u);
  EXPECT_EQ((*set)[1].values[0].second, 2);
  EXPECT_EQ(&gathered.info()->as_views(gathered.raw()), static_cast<const ViewsBase*>(set));
}

}  // namespace
}  // namespace vp
