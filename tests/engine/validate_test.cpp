// One test per validation error: each asserts the message and the file:line:col it points at.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/engine_fixture.hpp"

namespace vp::test {
namespace {

using ::testing::HasSubstr;

// Expects exactly one error, containing `message`, at line:col.
void expect_error(const std::string& yaml, int line, int col, const std::string& message,
                  const engine::ReadOptions& options = {}) {
  Checked c = check(yaml, options);
  ASSERT_FALSE(c.plan.has_value()) << "accepted:\n" << yaml;
  ASSERT_EQ(c.diagnostics.error_count(), 1u) << c.text();
  const engine::Diagnostic& d = c.diagnostics.all().front();
  EXPECT_EQ(d.where.file, "t.yaml");
  EXPECT_EQ(d.where.line, line) << c.text();
  EXPECT_EQ(d.where.column, col) << c.text();
  EXPECT_THAT(d.format(), HasSubstr(message));
}

const char* kHeader = "vpipe: 1\nsource: {type: test.Source}\n";

TEST(Validate, AcceptsAWellFormedPipeline) {
  Checked c = check(std::string(kHeader) +
                    "stages:\n"
                    "  - {id: add, type: test.Add, in: {value: source.value}, params: {add: 2}}\n"
                    "sinks:\n"
                    "  - {type: test.Collect, in: {value: add.value}}\n");
  ASSERT_TRUE(c.plan.has_value()) << c.text();
  ASSERT_EQ(c.plan->nodes.size(), 2u);
  EXPECT_EQ(std::get<double>(c.plan->nodes[1].params.values().at("add")), 2.0);
  EXPECT_EQ(std::get<std::int64_t>(c.plan->nodes[1].params.values().at("jitter_us")), 0) << "default filled in";
}

TEST(Validate, UnknownStageTypeSuggestsTheClosest) {
  expect_error(std::string(kHeader) + "stages:\n  - {id: a, type: test.Ad, in: {value: source.value}}\n", 4, 19,
               "stage 'a': unknown stage type 'test.Ad'; did you mean 'test.Add'?");
}

TEST(Validate, EmptyTypeIsAnError) {
  expect_error(std::string("vpipe: 1\nvariables: {t: \"\"}\nsource: {type: test.Source}\n") +
                   "stages:\n  - {id: a, type: \"${t}\", in: {value: source.value}}\n",
               5, 19, "stage 'a': no 'type' given");
}

TEST(Validate, MissingTypeIsAnError) {
  expect_error(std::string(kHeader) + "stages:\n  - {id: a, in: {value: source.value}}\n", 4, 5,
               "stage 'a': no 'type' given");
}

TEST(Validate, NodeOfTheWrongKindSaysWhereItBelongs) {
  expect_error(std::string(kHeader) + "stages:\n  - {id: a, type: test.Collect}\n", 4, 19,
               "'test.Collect' is a sink, not a stage: it belongs under 'sinks:'");
}

TEST(Validate, UnknownInputPortSuggestsTheClosest) {
  expect_error(
      std::string(kHeader) + "stages:\n  - {id: a, type: test.Add, in: {value: source.value, ofset: source.value}}\n",
      4, 55, "'test.Add' has no input 'ofset'; did you mean 'offset'?");
}

TEST(Validate, UnknownOutputPortOfTheProducer) {
  expect_error(std::string(kHeader) + "stages:\n  - {id: a, type: test.Add, in: {value: source.valu}}\n", 4, 41,
               "input 'value': stage 'source (test.Source)' has no output 'valu'; did you mean 'value'?");
}

TEST(Validate, UnknownProducerStage) {
  expect_error(std::string(kHeader) +
                   "stages:\n  - {id: first, type: test.Add, in: {value: source.value}}\n"
                   "  - {id: b, type: test.Add, in: {value: frist.value}}\n",
               5, 41, "unknown stage 'frist' in 'frist.value'; did you mean 'first'?");
}

TEST(Validate, UnknownParameterSuggestsTheClosest) {
  expect_error(
      std::string(kHeader) + "stages:\n  - {id: a, type: test.Add, in: {value: source.value}, params: {ad: 1}}\n", 4,
      65, "stage 'a (test.Add)': unknown parameter 'ad'; did you mean 'add'?");
}

TEST(Validate, TypeMismatchNamesBothTypes) {
  expect_error(std::string(kHeader) +
                   "stages:\n  - {id: img, type: test.ImageOut}\n"
                   "  - {id: a, type: test.Add, in: {value: img.image}}\n",
               5, 41, "type mismatch: input 'value' expects vp.Measurements but 'img.image' provides vp.Image");
}

TEST(Validate, MissingRequiredInput) {
  expect_error(std::string(kHeader) + "stages:\n  - {id: a, type: test.Add}\n", 4, 5,
               "stage 'a (test.Add)': missing required input 'value' (vp.Measurements: v)");
}

TEST(Validate, OptionalInputMayStayUnconnected) {
  Checked c = check(std::string(kHeader) + "stages:\n  - {id: a, type: test.Add, in: {value: source.value}}\n");
  EXPECT_TRUE(c.plan.has_value()) << c.text();
}

TEST(Validate, DuplicateStageId) {
  expect_error(std::string(kHeader) +
                   "stages:\n  - {id: a, type: test.Add, in: {value: source.value}}\n"
                   "  - {id: a, type: test.Add, in: {value: source.value}}\n",
               5, 10, "duplicate stage id 'a' (already used by line 4)");
}

TEST(Validate, ParameterOfTheWrongType) {
  expect_error(std::string(kHeader) +
                   "stages:\n  - {id: a, type: test.Add, in: {value: source.value}, params: {jitter_us: fast}}\n",
               4, 76, "parameter 'jitter_us': expected an integer, got 'fast'");
}

TEST(Validate, ParameterOutOfRange) {
  expect_error(std::string(kHeader) +
                   "stages:\n  - {id: a, type: test.Add, in: {value: source.value}, params: {jitter_us: -5}}\n",
               4, 76, "parameter 'jitter_us': value -5 is out of range [0, 1e+06]");
}

TEST(Validate, ParameterNotAmongTheChoices) {
  expect_error(std::string(kHeader) +
                   "stages:\n  - {id: a, type: test.WrongOutput, in: {value: source.value}, params: {mode: nne}}\n",
               4, 79, "parameter 'mode': 'nne' is not one of: type, none; did you mean 'none'?");
}

TEST(Validate, MissingRequiredParameter) {
  expect_error(std::string(kHeader) + "stages:\n  - {id: r, type: test.Record, in: {value: source.value}}\n", 4, 5,
               "missing required parameter 'path' (string: File to append keys to)");
}

TEST(Validate, UndefinedVariable) {
  expect_error(
      std::string(kHeader) +
          "stages:\n  - {id: r, type: test.Record, in: {value: source.value}, params: {path: \"${logdir}/k\"}}\n",
      4, 74, "undefined variable '${logdir}'");
}

TEST(Validate, UndefinedVariableSuggestsADeclaredOne) {
  expect_error(
      std::string("vpipe: 1\nvariables: {logdir: /tmp}\nsource: {type: test.Source}\n") +
          "stages:\n  - {id: r, type: test.Record, in: {value: source.value}, params: {path: \"${logdri}/k\"}}\n",
      5, 74, "undefined variable '${logdri}'; did you mean 'logdir'?");
}

TEST(Validate, InputAndOutputVariablesNameTheirFlags) {
  expect_error(
      std::string(kHeader) +
          "stages:\n  - {id: r, type: test.Record, in: {value: source.value}, params: {path: \"${output}/k\"}}\n",
      4, 74, "variable '${output}' has no value: pass --output DIR");
}

TEST(Validate, VariablesFromTheCommandLineAreSubstituted) {
  engine::ReadOptions options;
  options.set["logdir"] = "/var/log";
  Checked c =
      check(std::string(kHeader) +
                "stages:\n  - {id: r, type: test.Record, in: {value: source.value}, params: {path: \"${logdir}/k\"}}\n",
            options);
  ASSERT_TRUE(c.plan.has_value()) << c.text();
  EXPECT_EQ(std::get<std::string>(c.plan->nodes[1].params.values().at("path")), "/var/log/k");
}

TEST(Validate, SetOfAStageParameterOverridesTheFile) {
  engine::ReadOptions options;
  options.set["a.add"] = "7.5";
  Checked c = check(
      std::string(kHeader) + "stages:\n  - {id: a, type: test.Add, in: {value: source.value}, params: {add: 1}}\n",
      options);
  ASSERT_TRUE(c.plan.has_value()) << c.text();
  EXPECT_EQ(std::get<double>(c.plan->nodes[1].params.values().at("add")), 7.5);
}

TEST(Validate, SetOfAnUnknownVariableIsAnError) {
  engine::ReadOptions options;
  options.set["templat"] = "x";
  Checked c = check(std::string("vpipe: 1\nvariables: {template: a}\nsource: {type: test.Source}\n"), options);
  ASSERT_FALSE(c.plan.has_value());
  EXPECT_THAT(
      c.text(),
      HasSubstr(
          "<command line>: error: --set templat: the pipeline has no variable 'templat'; did you mean 'template'?"));
}

TEST(Validate, CycleListsItsMembers) {
  expect_error(std::string(kHeader) +
                   "stages:\n  - {id: a, type: test.Add, in: {value: c.value}}\n"
                   "  - {id: b, type: test.Add, in: {value: a.value}}\n"
                   "  - {id: c, type: test.Add, in: {value: b.value}}\n",
               4, 5, "cycle between stages: a -> b -> c -> a");
}

TEST(Validate, StageFeedingItselfIsACycle) {
  expect_error(
      std::string(kHeader) + "stages:\n  - {id: a, type: test.Add, in: {value: source.value, offset: a.value}}\n", 4, 5,
      "cycle between stages: a -> a");
}

TEST(Validate, UnsupportedSchemaVersion) {
  expect_error("vpipe: 2\nsource: {type: test.Source}\n", 1, 8,
               "unsupported schema version '2' (this vpipe reads 'vpipe: 1')");
}

TEST(Validate, MissingSchemaVersionDoesNotHideOtherErrors) {
  Checked c = check("source: {type: test.Sourc}\n");
  ASSERT_EQ(c.diagnostics.error_count(), 2u) << c.text();
  EXPECT_THAT(c.text(), HasSubstr("t.yaml:1:1: error: missing schema version: the file must start with 'vpipe: 1'"));
  EXPECT_THAT(c.text(), HasSubstr("unknown source type 'test.Sourc'; did you mean 'test.Source'?"));
}

TEST(Validate, MalformedYamlPointsAtTheProblem) {
  expect_error("vpipe: 1\nstages: [\n  {id: a\n", 4, 1, "malformed YAML");
}

TEST(Validate, UnknownTopLevelKeySuggestsTheClosest) {
  expect_error(std::string(kHeader) + "stage:\n  - {id: a, type: test.Add, in: {value: source.value}}\n", 3, 1,
               "unknown key 'stage'; did you mean 'stages'?");
}

TEST(Validate, OncePerRunStageCannotTakePerItemValues) {
  expect_error(std::string(kHeader) + "stages:\n  - {id: o, type: test.OnceWithInput, in: {value: source.value}}\n", 4,
               51, "a stage that runs once per run cannot take per-item values from 'source'");
}

TEST(Validate, ReportsEveryErrorAtOnce) {
  Checked c = check(std::string(kHeader) +
                    "stages:\n"
                    "  - {id: a, type: test.Ad, in: {value: source.value}}\n"
                    "  - {id: b, type: test.Add, in: {value: source.value}, params: {ad: 1}}\n"
                    "  - {id: b, type: test.Add}\n");
  EXPECT_EQ(c.diagnostics.error_count(), 4u) << c.text();
}

}  // namespace
}  // namespace vp::test
