#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vp/contract.hpp>
#include <vp/types/measurements.hpp>

#include "pipeline/param_values.hpp"

namespace vp::engine {
namespace {

ParamSpec spec(ParamType type) {
  ParamSpec s;
  s.name = "p";
  s.type = type;
  return s;
}

TEST(ParseParam, BooleansAcceptYamlSpellings) {
  ParamValue v;
  for (const char* t : {"true", "True", "yes", "on"}) {
    ASSERT_EQ(parse_param(spec(ParamType::boolean), t, v), "") << t;
    EXPECT_TRUE(std::get<bool>(v)) << t;
  }
  ASSERT_EQ(parse_param(spec(ParamType::boolean), "off", v), "");
  EXPECT_FALSE(std::get<bool>(v));
  EXPECT_NE(parse_param(spec(ParamType::boolean), "1", v), "");
}

TEST(ParseParam, IntegersAreStrict) {
  ParamValue v;
  ASSERT_EQ(parse_param(spec(ParamType::integer), "-42", v), "");
  EXPECT_EQ(std::get<std::int64_t>(v), -42);
  EXPECT_NE(parse_param(spec(ParamType::integer), "4.5", v), "");
  EXPECT_NE(parse_param(spec(ParamType::integer), "12abc", v), "");
  EXPECT_NE(parse_param(spec(ParamType::integer), "", v), "");
  EXPECT_NE(parse_param(spec(ParamType::integer), "99999999999999999999", v), "") << "overflow";
}

TEST(ParseParam, RealsRejectNonFiniteValues) {
  ParamValue v;
  ASSERT_EQ(parse_param(spec(ParamType::real), "2.5e-1", v), "");
  EXPECT_DOUBLE_EQ(std::get<double>(v), 0.25);
  ASSERT_EQ(parse_param(spec(ParamType::real), "3", v), "");
  EXPECT_DOUBLE_EQ(std::get<double>(v), 3.0);
  EXPECT_NE(parse_param(spec(ParamType::real), "nan", v), "");
  EXPECT_NE(parse_param(spec(ParamType::real), "inf", v), "");
}

TEST(ParseParam, RangesAreInclusive) {
  ParamSpec s = spec(ParamType::real);
  s.range(0, 1);
  ParamValue v;
  EXPECT_EQ(parse_param(s, "0", v), "");
  EXPECT_EQ(parse_param(s, "1", v), "");
  EXPECT_EQ(parse_param(s, "1.0001", v), "value 1.0001 is out of range [0, 1]");
  s.max.reset();
  EXPECT_EQ(parse_param(s, "-1", v), "value -1 is out of range [0, inf]");
}

struct Bound {
  int n = 0;
  double x = 0;
  std::int64_t big = 0;
  std::string s;
  bool flag = false;
  enum class Mode { fast, careful } mode = Mode::fast;
};

Contract bound_contract() {
  Contract c;
  c.param("n", &Bound::n, 3, "an int");
  c.param("x", &Bound::x, 0.5, "a double");
  c.param("big", &Bound::big, 1, "a 64-bit int");
  c.required_param("s", &Bound::s, "a string");
  c.param("flag", &Bound::flag, false, "a bool");
  c.choice("mode", &Bound::mode, Bound::Mode::fast, {{"fast", Bound::Mode::fast}, {"careful", Bound::Mode::careful}},
           "an enum by name");
  return c;
}

TEST(Params, SettingsFillEveryBoundMember) {
  Contract c = bound_contract();
  Params p({{"n", ParamValue(std::int64_t{7})},
            {"x", ParamValue(std::int64_t{2})},
            {"big", ParamValue(std::int64_t{5000000000})},
            {"s", ParamValue(std::string("text"))},
            {"flag", ParamValue(true)},
            {"mode", ParamValue(std::string("careful"))}},
           &c.params());
  const Bound b = p.settings<Bound>();
  EXPECT_EQ(b.n, 7);
  EXPECT_DOUBLE_EQ(b.x, 2.0) << "an integer value fills a floating-point member";
  EXPECT_EQ(b.big, 5000000000);
  EXPECT_EQ(b.s, "text");
  EXPECT_TRUE(b.flag);
  EXPECT_EQ(b.mode, Bound::Mode::careful);
}

TEST(Params, DeclaredTypesAndDefaultsFollowTheMembers) {
  Contract c = bound_contract();
  EXPECT_EQ(c.find_param("n")->type, ParamType::integer);
  EXPECT_EQ(c.find_param("x")->type, ParamType::real);
  EXPECT_EQ(c.find_param("flag")->type, ParamType::boolean);
  EXPECT_EQ(c.find_param("mode")->type, ParamType::string);
  EXPECT_EQ(c.find_param("mode")->choices, (std::vector<std::string>{"fast", "careful"}));
  EXPECT_EQ(std::get<std::string>(*c.find_param("mode")->default_value), "fast");
  EXPECT_EQ(std::get<std::int64_t>(*c.find_param("n")->default_value), 3);
  EXPECT_FALSE(c.find_param("s")->default_value) << "required";
}

// What an int member can hold bounds its parameter until a range narrows it, so validate refuses
// a value open() could not take.
TEST(Params, AMembersTypeBoundsItsParameter) {
  Contract c;
  c.param("n", &Bound::n, 0, "an int");
  const ParamSpec& n = *c.find_param("n");
  ASSERT_TRUE(n.min && n.max);
  EXPECT_EQ(*n.max, 2147483647.0);
  ParamValue v;
  EXPECT_THAT(parse_param(n, "5000000000", v), ::testing::HasSubstr("out of range [-2147483648, 2147483647]"));
  c.param("big", &Bound::big, 0, "a 64-bit int");
  EXPECT_FALSE(c.find_param("big")->max) << "an int64 member holds any integer";
}

TEST(Params, NoSilentNarrowing) {
  Contract c;
  c.param("n", &Bound::n, 0, "an int");
  Params p({{"n", ParamValue(std::int64_t{5000000000})}}, &c.params());
  EXPECT_THROW(p.settings<Bound>(), Error);
}

TEST(Params, SettingsOfAnotherStructAreRefused) {
  struct Other {
    int n = 0;
  };
  Contract c;
  c.param("n", &Bound::n, 0, "an int");
  Params p({{"n", ParamValue(std::int64_t{1})}}, &c.params());
  EXPECT_THROW(p.settings<Other>(), Error);
  EXPECT_THROW(c.param("m", &Other::n, 0, "bound to another struct"), Error);
}

TEST(Contract, RulesJudgeTheWholeSettings) {
  Contract c;
  c.param("n", &Bound::n, 0, "an int");
  c.param("x", &Bound::x, 0.0, "a double");
  c.rule<Bound>("n is not above x", [](const Bound& b) -> ParamProblem {
    if (b.n > b.x) return {"n", "is above 'x'"};
    return {};
  });
  ASSERT_EQ(c.rules().size(), 1u);
  const ParamProblem bad =
      c.rules()[0].check(Params({{"n", ParamValue(std::int64_t{2})}, {"x", ParamValue(1.0)}}, &c.params()));
  EXPECT_TRUE(bad);
  EXPECT_EQ(bad.param, "n");
  EXPECT_FALSE(c.rules()[0].check(Params({{"n", ParamValue(std::int64_t{1})}, {"x", ParamValue(1.0)}}, &c.params())));
}

TEST(ParamText, RoundTripsThroughParseParam) {
  ParamSpec s = spec(ParamType::real);
  ParamValue v;
  ASSERT_EQ(parse_param(s, param_text(ParamValue(0.1)), v), "");
  EXPECT_EQ(std::get<double>(v), 0.1);
  EXPECT_EQ(param_text(ParamValue(std::string("a b"))), "a b");
  EXPECT_EQ(param_text(ParamValue(true)), "true");
}

TEST(Contract, RejectsDuplicateDeclarations) {
  Contract c;
  c.param("a", &Bound::n, 1, "doc");
  EXPECT_THROW(c.param("a", &Bound::x, 2.0, "doc"), Error);
  c.input<Measurements>("in", "doc");
  EXPECT_THROW(c.input<Measurements>("in", "doc"), Error);
}

}  // namespace
}  // namespace vp::engine
