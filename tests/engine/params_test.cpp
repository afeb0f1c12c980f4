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

TEST(Params, GetChecksTheCxxType) {
  Params p({{"n", ParamValue(std::int64_t{3})}, {"s", ParamValue(std::string("x"))}});
  EXPECT_EQ(p.get<int>("n"), 3);
  EXPECT_DOUBLE_EQ(p.get<double>("n"), 3.0) << "an integer may be read as a double";
  EXPECT_THROW(p.get<std::string>("n"), Error);
  EXPECT_THROW(p.get<int>("missing"), Error);
  Params big({{"n", ParamValue(std::int64_t{5000000000})}});
  EXPECT_EQ(big.get<std::int64_t>("n"), 5000000000);
  EXPECT_THROW(big.get<int>("n"), Error) << "no silent narrowing";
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
  c.param("a", 1, "doc");
  EXPECT_THROW(c.param("a", 2.0, "doc"), Error);
  c.input<Measurements>("in", "doc");
  EXPECT_THROW(c.input<Measurements>("in", "doc"), Error);
}

}  // namespace
}  // namespace vp::engine
