// Maps over an item's views and once-per-run propagation: what the engine runs per view, per item
// and once, and how the validator reports what cannot work.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/engine_fixture.hpp"

namespace vp::test {
namespace {

using ::testing::HasSubstr;

std::string source(int count, int views) {
  return "vpipe: 1\nsource: {type: test.Source, params: {count: " + std::to_string(count) +
         ", views: " + std::to_string(views) + "}}\n";
}

// Each view's value + 0.5 after a jittered delay (so that views finish out of order), gathered
// into one set per item and summed.
const std::string kMapped =
    "stages:\n"
    "  - id: each_view\n"
    "    map: source.views\n"
    "    stages:\n"
    "      - {id: add, type: test.Add, in: {value: each_view.each}, params: {add: 0.5, jitter_us: 2000}}\n"
    "      - {id: count, type: test.Count, in: {value: add.value}}\n"
    "  - {id: sum, type: test.Sum, in: {values: count.value}}\n"
    "sinks:\n"
    "  - {type: test.Collect, in: {value: sum.value, views: count.value}}\n";

TEST(Map, RunsTheChainOncePerViewAndHandsOnTheViewsInOrder) {
  for (int n : {1, 2}) {
    engine::RunSummary s = run(source(3, 4) + kMapped, jobs(n));
    EXPECT_EQ(s.ok, 3u);
    std::vector<Collected> got = collected();
    ASSERT_EQ(got.size(), 3u);
    for (std::size_t i = 0; i < got.size(); ++i) {
      ASSERT_EQ(got[i].views.size(), 4u) << "jobs " << n;
      double sum = 0;
      for (std::size_t v = 0; v < 4; ++v) {
        EXPECT_EQ(got[i].views[v].first, "v" + std::to_string(v)) << "jobs " << n << ": views in view order";
        EXPECT_DOUBLE_EQ(got[i].views[v].second, 100.0 * static_cast<double>(i) + static_cast<double>(v) + 0.5);
        sum += got[i].views[v].second;
      }
      EXPECT_DOUBLE_EQ(got[i].value, sum) << "the stage after the map sees the whole set";
    }
    EXPECT_EQ(counters().count_runs, 12) << "3 items x 4 views";
  }
}

// The same chain run on each view alone, as four single-view runs would, gives the same values.
TEST(Map, GivesWhatSeparateRunsOfEachViewGive) {
  run(source(2, 4) + kMapped, jobs(2));
  std::vector<Collected> mapped = collected();
  for (int view = 0; view < 4; ++view) {
    // One item per view: the item's index i is the view's value (100 i + view) in a set of one.
    run("vpipe: 1\nsource: {type: test.Source, params: {count: 200}}\n"
        "stages:\n  - {id: add, type: test.Add, in: {value: source.value}, params: {add: 0.5}}\n"
        "sinks:\n  - {type: test.Collect, in: {value: add.value}}\n",
        jobs(1));
    std::vector<Collected> alone = collected();
    for (std::size_t item = 0; item < mapped.size(); ++item) {
      const std::size_t as_index = 100 * item + static_cast<std::size_t>(view);
      EXPECT_DOUBLE_EQ(mapped[item].views[static_cast<std::size_t>(view)].second, alone[as_index].value);
    }
  }
}

TEST(Map, StagesInAMapSeeTheirViewAndOthersTheFirst) {
  run(source(2, 3) + kMapped, jobs(2));
  std::vector<std::string> seen = counters().views_seen;
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(seen, (std::vector<std::string>{"item000/v0", "item000/v1", "item000/v2", "item001/v0", "item001/v1",
                                            "item001/v2"}));
  run(source(1, 3) +
      "stages:\n  - {id: count, type: test.Count, in: {value: source.value}}\n"
      "sinks:\n  - {type: test.Collect, in: {value: count.value}}\n");
  EXPECT_EQ(counters().views_seen, std::vector<std::string>{"item000/v0"}) << "outside a map: the first view";
}

TEST(Map, AViewThatFailsFailsTheItemNamingTheView) {
  engine::RunSummary s =
      run(source(2, 3) +
              "stages:\n"
              "  - id: each_view\n"
              "    map: source.views\n"
              "    stages:\n"
              "      - {id: fail, type: test.Fail, in: {value: each_view.each}, params: {on: item001}}\n"
              "sinks:\n  - {type: test.Collect, in: {views: fail.value}}\n",
          jobs(2));
  EXPECT_EQ(s.ok, 1u);
  EXPECT_EQ(s.failed, 1u);
  std::vector<Collected> got = collected();
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[1].status, ItemStatus::failed);
  EXPECT_EQ(got[1].error, "view 'v0': test failure for item001") << "the first failing view, in view order";
}

TEST(Map, AMapOverOnceValuesRunsOnceAndItsStagesToo) {
  engine::Plan plan = *check(source(50, 1) +
                             "stages:\n"
                             "  - {id: once, type: test.Once}\n"
                             "  - {id: add, type: test.Add, in: {value: once.value}, params: {add: 1}}\n"
                             "  - {id: count, type: test.Count, in: {value: add.value}}\n"
                             "  - {id: per_item, type: test.Add, in: {value: source.value, offset: count.value}}\n"
                             "sinks:\n  - {type: test.Collect, in: {value: per_item.value}}\n")
                           .plan;
  auto node = [&](const std::string& id) {
    return *std::find_if(plan.nodes.begin(), plan.nodes.end(), [&](const engine::PlanNode& n) { return n.id == id; });
  };
  EXPECT_TRUE(node("once").runs_once);
  EXPECT_TRUE(node("add").runs_once) << "every input from a once-per-run stage";
  EXPECT_TRUE(node("count").runs_once);
  EXPECT_FALSE(node("per_item").runs_once);
  EXPECT_FALSE(node("source").runs_once);
}

// The done-means count: a once-per-run chain runs exactly once for 100 items.
TEST(OncePerRun, AChainFedOnlyByOncePerRunStagesRunsOnceFor100Items) {
  engine::RunSummary s = run(source(100, 1) +
                                 "stages:\n"
                                 "  - {id: once, type: test.Once}\n"
                                 "  - {id: add, type: test.Add, in: {value: once.value}, params: {add: 1}}\n"
                                 "  - {id: count, type: test.Count, in: {value: add.value}}\n"
                                 "  - {id: per_item, type: test.Add, in: {value: source.value, offset: count.value}, "
                                 "params: {add: 0}}\n"
                                 "sinks:\n  - {type: test.Collect, in: {value: per_item.value}}\n",
                             jobs(2));
  EXPECT_EQ(s.ok, 100u);
  EXPECT_EQ(counters().once_runs, 1);
  EXPECT_EQ(counters().count_runs, 1) << "test.Count, fed by the once-per-run chain, ran once";
  std::vector<Collected> got = collected();
  ASSERT_EQ(got.size(), 100u);
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_DOUBLE_EQ(got[i].value, static_cast<double>(i) + 1001.0);
}

// A view sphere's templates, their edges, their lines: a map over a once-per-run set runs once.
TEST(OncePerRun, AMapOverAOncePerRunSetRunsOnce) {
  const std::string yaml = source(20, 1) +
                           "stages:\n"
                           "  - {id: sphere, type: test.OnceViews, params: {views: 6}}\n"
                           "  - id: each_view\n"
                           "    map: sphere.views\n"
                           "    stages:\n"
                           "      - {id: count, type: test.Count, in: {value: each_view.each}}\n"
                           "  - {id: sum, type: test.Sum, in: {values: count.value}}\n"
                           "  - {id: per_item, type: test.Add, in: {value: source.value, offset: sum.value}, "
                           "params: {add: 0}}\n"
                           "sinks:\n  - {type: test.Collect, in: {value: per_item.value}}\n";
  Checked c = check(yaml);
  ASSERT_TRUE(c.plan) << c.text();
  ASSERT_EQ(c.plan->maps.size(), 1u);
  EXPECT_TRUE(c.plan->maps[0].runs_once);
  engine::RunSummary s = run(yaml, jobs(2));
  EXPECT_EQ(s.ok, 20u);
  EXPECT_EQ(counters().count_runs, 6) << "once per view, once per run";
  std::vector<Collected> got = collected();
  ASSERT_EQ(got.size(), 20u);
  EXPECT_DOUBLE_EQ(got[3].value, 3.0 + (0 + 1 + 2 + 3 + 4 + 5)) << "every item sees the gathered set";
}

// The source's listing and every once-per-run stage are tried before the first item; all their
// failures are reported together, and what depends on a failed stage is not run.
TEST(OncePerRun, StartUpErrorsAreReportedTogether) {
  try {
    run("vpipe: 1\nsource: {type: test.Source, params: {list_error: \"the input folder is gone\"}}\n"
        "stages:\n"
        "  - {id: fail_once, type: test.FailOnce}\n"
        "  - {id: uses, type: test.Count, in: {value: fail_once.value}}\n"
        "  - {id: other, type: test.Once}\n");
    FAIL() << "the run started";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("source 'source (test.Source)': the input folder is gone"));
    EXPECT_THAT(e.what(), HasSubstr("stage 'fail_once (test.FailOnce)' failed: the model file is corrupt"));
    EXPECT_EQ(counters().count_runs, 0) << "what depends on the failed stage is not run";
    EXPECT_EQ(counters().once_runs, 1) << "the other once-per-run stage still ran";
  }
}

// --- what the validator refuses ---------------------------------------------------------------

void expect_error(const std::string& yaml, int line, int col, const std::string& message) {
  Checked c = check(yaml);
  ASSERT_FALSE(c.plan.has_value()) << "accepted:\n" << yaml;
  ASSERT_EQ(c.diagnostics.error_count(), 1u) << c.text();
  const engine::Diagnostic& d = c.diagnostics.all().front();
  EXPECT_EQ(d.where.line, line) << c.text();
  EXPECT_EQ(d.where.column, col) << c.text();
  EXPECT_THAT(d.format(), HasSubstr(message));
}

TEST(MapValidation, TheSetMustBeViews) {
  expect_error(source(1, 2) +
                   "stages:\n  - id: m\n    map: source.value\n    stages:\n"
                   "      - {id: a, type: test.Add, in: {value: m.each}}\n",
               5, 10, "map: 'source.value' provides vp.Measurements, not a set of views to map over");
}

TEST(MapValidation, EachIsOnlyDefinedInsideTheMap) {
  expect_error(source(1, 2) +
                   "stages:\n  - id: m\n    map: source.views\n    stages:\n"
                   "      - {id: a, type: test.Add, in: {value: m.each}}\n"
                   "  - {id: b, type: test.Add, in: {value: m.each}}\n",
               8, 41, "'m.each' is only defined for the stages listed under map 'm'");
}

TEST(MapValidation, OutsideTheMapAnOutputIsASetOfViews) {
  expect_error(source(1, 2) +
                   "stages:\n  - id: m\n    map: source.views\n    stages:\n"
                   "      - {id: a, type: test.Add, in: {value: m.each}}\n"
                   "  - {id: b, type: test.Add, in: {value: a.value}}\n",
               8, 41,
               "type mismatch: input 'value' expects vp.Measurements but 'a.value' provides "
               "vp.Views<vp.Measurements> (one per view: 'a' runs in a map");
}

TEST(MapValidation, SerialStagesCannotRunInAMap) {
  expect_error(source(1, 2) +
                   "stages:\n  - id: m\n    map: source.views\n    stages:\n"
                   "      - {id: s, type: test.Serial, in: {value: m.each}}\n",
               7, 23, "a serial stage cannot run in map 'm'");
}

TEST(MapValidation, AStageThatUsesNoViewBelongsOutside) {
  expect_error(source(1, 2) +
                   "stages:\n  - id: m\n    map: source.views\n    stages:\n"
                   "      - {id: a, type: test.Add, in: {value: m.each}}\n"
                   "      - {id: b, type: test.Add, in: {value: source.value}}\n",
               8, 9, "uses no view of map 'm' (neither 'm.each' nor a stage that does): list it outside the map");
}

TEST(MapValidation, MapErrorsComeWithTheOthers) {
  Checked c = check(source(1, 2) +
                    "stages:\n  - id: m\n    map: source.views\n    stages:\n"
                    "      - {id: s, type: test.Serial, in: {value: m.each}}\n"
                    "  - {id: x, type: test.Ad, in: {value: source.value}}\n");
  ASSERT_FALSE(c.plan);
  EXPECT_EQ(c.diagnostics.error_count(), 2u) << c.text();
  EXPECT_THAT(c.text(), HasSubstr("a serial stage cannot run in map 'm'"));
  EXPECT_THAT(c.text(), HasSubstr("unknown stage type 'test.Ad'"));
}

TEST(MapValidation, MapsDoNotNest) {
  Checked c = check(source(1, 2) +
                    "stages:\n  - id: m\n    map: source.views\n    stages:\n"
                    "      - {id: n, map: source.views, stages: [{id: a, type: test.Add, in: {value: "
                    "n.each}}]}\n");
  ASSERT_FALSE(c.plan);
  EXPECT_THAT(c.text(), HasSubstr("a map cannot run inside another map ('m')"));
}

TEST(MapValidation, AStageThatMakesASetOfViewsCannotRunInAMap) {
  expect_error(source(1, 2) +
                   "stages:\n  - id: m\n    map: source.views\n    stages:\n"
                   "      - {id: v, type: test.MakeViews, in: {value: m.each}}\n",
               7, 23, "output 'views' is vp.Views<vp.Measurements>, a set of views itself");
}

TEST(OncePerRun, EveryStageThatCannotOpenIsReported) {
  try {
    run(source(2, 1) +
        "stages:\n"
        "  - {id: a, type: test.FailOpen, in: {value: source.value}, params: {why: first}}\n"
        "  - {id: b, type: test.FailOpen, in: {value: a.value}, params: {why: second}}\n");
    FAIL() << "the run started";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("stage 'a (test.FailOpen)' cannot start: first"));
    EXPECT_THAT(e.what(), HasSubstr("stage 'b (test.FailOpen)' cannot start: second"));
  }
}

TEST(MapValidation, ACycleThroughAMapIsACycle) {
  expect_error(source(1, 2) +
                   "stages:\n  - id: m\n    map: source.views\n    stages:\n"
                   "      - {id: a, type: test.Add, in: {value: m.each, offset: b.value}}\n"
                   "  - {id: b, type: test.Sum, in: {values: a.value}}\n",
               8, 5, "cycle between stages: b -> m -> b");
}

}  // namespace
}  // namespace vp::test
