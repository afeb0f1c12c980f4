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

// Ids are checked without std::regex, whose matcher recursed once per character: a 50,000-character
// id overflowed the stack. It is an error quoting the id's start and its length.
TEST(Validate, AnOverlongIdIsAnErrorNotACrash) {
  const std::string id(50000, 'x');
  expect_error(std::string(kHeader) + "stages:\n  - {id: " + id + ", type: test.Add, in: {value: source.value}}\n", 4,
               10, "stage id '" + std::string(40, 'x') + "... (50000 characters)' is too long: at most 128 characters");
  expect_error(std::string(kHeader) + "stages:\n  - {id: " + std::string(128, 'y') +
                   ", type: test.Add, in: {value: source.value}}\n  - {id: " + std::string(129, 'z') +
                   ", type: test.Add, in: {value: source.value}}\n",
               5, 10, "is too long: at most 128 characters");
}

TEST(Validate, AStageNamedSourceClashesWithTheSource) {
  expect_error(std::string(kHeader) + "stages:\n  - {id: source, type: test.Add, in: {value: source.value}}\n", 4, 10,
               "duplicate stage id 'source' (already used by the source)");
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

// --- variables -------------------------------------------------------------------------------

std::string record_at(const std::string& variables, const std::string& path) {
  return "vpipe: 1\n" + variables +
         "source: {type: test.Source}\nstages:\n  - {id: r, type: test.Record, in: {value: "
         "source.value}, params: {path: \"" +
         path + "\"}}\n";
}

TEST(Variables, DefaultsMayUseOtherVariables) {
  Checked c = check(record_at("variables:\n  data: /srv/data\n  logs: \"${data}/logs\"\n", "${logs}/k"));
  ASSERT_TRUE(c.plan) << c.text();
  EXPECT_EQ(std::get<std::string>(c.plan->nodes[1].params.values().at("path")), "/srv/data/logs/k");
  engine::ReadOptions options;
  options.set["data"] = "/mnt";
  Checked set = check(record_at("variables:\n  data: /srv/data\n  logs: \"${data}/logs\"\n", "${logs}/k"), options);
  ASSERT_TRUE(set.plan) << set.text();
  EXPECT_EQ(std::get<std::string>(set.plan->nodes[1].params.values().at("path")), "/mnt/logs/k")
      << "a --set value flows into the defaults that use it";
}

TEST(Variables, AVariableDefinedInTermsOfItselfIsAnError) {
  Checked c = check(record_at("variables:\n  a: \"${b}/x\"\n  b: \"${a}/y\"\n", "${a}"));
  ASSERT_FALSE(c.plan);
  EXPECT_THAT(c.text(), HasSubstr("t.yaml:3:6: error: variable 'a' is defined in terms of itself: a -> b -> a"));
}

TEST(Variables, ARequiredVariableWithoutAValueStopsARunNamingItsSet) {
  const std::string yaml =
      record_at("variables:\n  template: {doc: \"The part's drawing\", required: true}\n", "${template}");
  Checked run_mode = check(yaml);
  ASSERT_FALSE(run_mode.plan);
  EXPECT_THAT(run_mode.text(), HasSubstr("t.yaml:6:74: error: stage 'r (test.Record)': variable '${template}' has no "
                                         "value: pass --set template=VALUE (The part's drawing)"));
  engine::ReadOptions validate;
  validate.placeholders = true;
  Checked checked = check(yaml, validate);
  ASSERT_TRUE(checked.plan) << checked.text();
  ASSERT_EQ(checked.plan->needed.size(), 1u);
  EXPECT_EQ(checked.plan->needed[0].name, "template");
  EXPECT_EQ(checked.plan->needed[0].doc, "The part's drawing");
  EXPECT_THAT(checked.text(), HasSubstr("t.yaml:6:74: note: a run needs --set template=VALUE (The part's drawing)"));
  EXPECT_EQ(std::get<std::string>(checked.plan->nodes[1].params.values().at("path")), "<template>");
}

TEST(Variables, ANullVariableIsRequiredAndARequiredOneHasNoDefault) {
  Checked null = check(record_at("variables:\n  t:\n", "${t}"));
  EXPECT_THAT(null.text(), HasSubstr("variable '${t}' has no value: pass --set t=VALUE"));
  Checked both = check(record_at("variables:\n  t: {default: x, required: true}\n", "${t}"));
  EXPECT_THAT(both.text(), HasSubstr("variable 't' is required but has a default"));
}

// A placeholder stands for a value validate does not have: nothing that depends on it is judged.
TEST(Variables, APlaceholderSkipsTheChecksOfItsValueOnly) {
  engine::ReadOptions validate;
  validate.placeholders = true;
  Checked c = check(
      "vpipe: 1\nvariables:\n  n: {required: true}\nsource: {type: test.Source}\nstages:\n"
      "  - {id: a, type: test.Add, in: {value: source.value}, params: {add: \"${n}\", jitter_us: -1}}\n",
      validate);
  ASSERT_FALSE(c.plan);
  ASSERT_EQ(c.diagnostics.error_count(), 1u) << c.text();
  EXPECT_THAT(c.text(), HasSubstr("parameter 'jitter_us': value -1 is out of range"));
}

TEST(Variables, DefaultsOfDefaultsAreExpandedOnceAndBounded) {
  std::string vars = "variables:\n  v0: abcdefgh\n";
  for (int i = 1; i <= 40; ++i)
    vars += "  v" + std::to_string(i) + ": \"${v" + std::to_string(i - 1) + "}${v" + std::to_string(i - 1) + "}\"\n";
  Checked c = check(record_at(vars, "${v40}"));  // 8 * 2^40 characters, if nothing stopped it
  ASSERT_FALSE(c.plan);
  EXPECT_THAT(c.text(), HasSubstr("error: variable 'v14' expands to more than 65536 characters"));
}

// --- path parameters, rules and exclusive inputs -------------------------------------------------

TEST(Validate, APathParameterMustNameWhatExists) {
  Checked c = check(
      "vpipe: 1\nsource: {type: test.Source}\nstages:\n"
      "  - {id: f, type: test.ReadFile, params: {path: /no/such/file}}\n");
  ASSERT_FALSE(c.plan);
  EXPECT_THAT(c.text(),
              HasSubstr("t.yaml:4:49: error: stage 'f (test.ReadFile)': parameter 'path': '/no/such/file' does "
                        "not exist (it must be an existing file)"));
  Checked folder = check(
      "vpipe: 1\nsource: {type: test.Source}\nstages:\n"
      "  - {id: f, type: test.ReadFile, params: {path: /tmp}}\n");
  EXPECT_THAT(folder.text(), HasSubstr("'/tmp' is not a file"));
}

TEST(Validate, ExactlyOneOfTheExclusiveInputs) {
  Checked none = check(std::string(kHeader) + "stages:\n  - {id: e, type: test.Either}\n");
  EXPECT_THAT(none.text(),
              HasSubstr("t.yaml:4:5: error: stage 'e (test.Either)': connect exactly one of the inputs 'a', 'b'"));
  Checked both =
      check(std::string(kHeader) + "stages:\n  - {id: e, type: test.Either, in: {a: source.value, b: source.value}}\n");
  EXPECT_THAT(both.text(), HasSubstr("connect exactly one of the inputs 'a', 'b'"));
  Checked one = check(std::string(kHeader) + "stages:\n  - {id: e, type: test.Either, in: {b: source.value}}\n");
  EXPECT_TRUE(one.plan) << one.text();
}

// --- what users tripped over ---------------------------------------------------------------------

TEST(Validate, DeepNestingIsNamedNotABadFile) {
  std::string deep = "vpipe: 1\nname: " + std::string(3000, '[') + std::string(3000, ']') + "\n";
  Checked c = check(deep);
  ASSERT_FALSE(c.plan);
  EXPECT_THAT(c.text(), HasSubstr("t.yaml:2:71: error: malformed YAML: collections nested more than 64 levels deep"));
}

}  // namespace
}  // namespace vp::test
