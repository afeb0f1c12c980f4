// Interrupted runs keep whole records in a file whose name says it is partial; --resume finishes
// them without running completed items again.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "support/cli.hpp"

namespace vp::test {
namespace {

using ::testing::HasSubstr;

std::vector<std::string> lines_of(const fs::path& file) {
  std::vector<std::string> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string item(int i) {
  char key[32];
  std::snprintf(key, sizeof key, "item%03d", i);
  return key;
}

void write_pipeline(const Scratch& dir, const std::string& middle) {
  std::ofstream(dir / "p.yaml")
      << "vpipe: 1\n"
         "variables: {crash_at: \"\", fail_on: \"\", jitter: 0}\n"
         "source: {type: test.Source, params: {count: 10}}\n"
         "stages:\n"
         "  - {id: record, type: test.Record, in: {value: source.value}, params: {path: \"${output}/processed.txt\"}}\n"
      << middle
      << "sinks:\n"
         "  - {type: io.JsonLines, in: {value: last.value}, params: {path: \"${output}/results.jsonl\"}}\n";
}

TEST(Resume, AfterACrashOnlyTheMissingItemsRun) {
  Scratch dir;
  write_pipeline(dir, "  - {id: last, type: test.Crash, in: {value: record.value}, params: {at: \"${crash_at}\"}}\n");
  std::vector<std::string> args{"run",    (dir / "p.yaml").string(), "-o", (dir / "out").string(), "--jobs", "1",
                                "--quiet"};

  Result first = vpipe(args, with_test_plugins() + " VP_TEST_CRASH_AT=item004");
  ASSERT_EQ(first.exit_code, 99) << "the process died mid-run: " << first.err;
  EXPECT_FALSE(fs::exists(dir / "out/results.jsonl")) << "nothing that looks complete";
  std::vector<nlohmann::json> kept = read_jsonl(dir / "out/results.jsonl.partial");
  ASSERT_GE(kept.size(), 1u);
  ASSERT_LE(kept.size(), 4u);
  for (std::size_t i = 0; i < kept.size(); ++i) EXPECT_EQ(kept[i]["item"], item(static_cast<int>(i)));
  fs::remove(dir / "out/processed.txt");

  std::vector<std::string> resume = args;
  resume.push_back("--resume");
  Result second = vpipe(resume, with_test_plugins());
  ASSERT_EQ(second.exit_code, 0) << second.err;
  std::vector<nlohmann::json> all = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(all.size(), 10u);
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(all[i]["item"], item(i));
    EXPECT_EQ(all[i]["status"], "ok");
  }
  std::vector<std::string> processed = lines_of(dir / "out/processed.txt");
  ASSERT_EQ(processed.size(), 10u - kept.size()) << "completed items are not run again";
  EXPECT_EQ(processed.front(), item(static_cast<int>(kept.size())));
  EXPECT_FALSE(fs::exists(dir / "out/results.jsonl.partial"));
  EXPECT_FALSE(fs::exists(dir / "out/results.jsonl.resume"));
}

TEST(Resume, InterruptKeepsPartialResultsAndExits130) {
  Scratch dir;
  write_pipeline(
      dir, "  - {id: last, type: test.Add, in: {value: record.value}, params: {add: 0, jitter_us: \"${jitter}\"}}\n");
  Result r = vpipe_interrupted_once(
      {"run", (dir / "p.yaml").string(), "-o", (dir / "out").string(), "--jobs", "1", "--set", "jitter=400000"},
      dir / "out/results.jsonl.partial", with_test_plugins());
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_THAT(r.err, HasSubstr("vpipe: stopping: finishing the "));
  EXPECT_THAT(r.err, HasSubstr(" item(s) in flight (Ctrl-C again to stop now)"));
  EXPECT_THAT(r.err, HasSubstr("interrupted after"));
  EXPECT_THAT(r.err, HasSubstr("rerun with --resume"));
  EXPECT_FALSE(fs::exists(dir / "out/results.jsonl"));
  std::size_t kept = read_jsonl(dir / "out/results.jsonl.partial").size();
  EXPECT_LT(kept, 10u);

  Result resumed =
      vpipe({"run", (dir / "p.yaml").string(), "-o", (dir / "out").string(), "--set", "jitter=400000", "--resume"},
            with_test_plugins());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_THAT(resumed.err, HasSubstr("resuming: " + std::to_string(kept) + " of 10 items are already done"));
  EXPECT_EQ(read_jsonl(dir / "out/results.jsonl").size(), 10u);
}

// Ctrl-C while every item has already started: the run still says it was interrupted (exit 130),
// and keeps its results as partial, as for any interrupted run.
TEST(Resume, InterruptWithEveryItemInFlightExits130) {
  Scratch dir;
  write_pipeline(
      dir, "  - {id: last, type: test.Add, in: {value: record.value}, params: {add: 0, jitter_us: \"${jitter}\"}}\n");
  // Both items start at once (--jobs 2) and take 0.15-1 s (the jitter is fixed per key); the
  // signal comes 50 ms after the results file opens.
  const std::string run = vpipe_command({"run", (dir / "p.yaml").string(), "-o", (dir / "out").string(), "--jobs", "2",
                                         "--set", "jitter=1000000", "--set", "source.count=2"},
                                        with_test_plugins());
  Result r = run_script(run + " >\"$1\" 2>\"$2\" & pid=$!; while kill -0 $pid 2>/dev/null && [ ! -e " +
                        quote((dir / "out/results.jsonl.partial").string()) +
                        " ]; do sleep 0.01; done; sleep 0.05; kill -INT $pid 2>/dev/null; wait $pid");
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_THAT(r.err, HasSubstr("finishing the 2 item(s) in flight (Ctrl-C again to stop now)"));
  EXPECT_FALSE(fs::exists(dir / "out/results.jsonl")) << "an interrupted run's results stay partial";
  EXPECT_EQ(read_jsonl(dir / "out/results.jsonl.partial").size(), 2u) << "both items finished";
}

TEST(Resume, RepeatedCrashesLoseNothing) {
  Scratch dir;
  write_pipeline(dir, "  - {id: last, type: test.Crash, in: {value: record.value}, params: {at: \"${crash_at}\"}}\n");
  std::vector<std::string> args{"run",    (dir / "p.yaml").string(), "-o", (dir / "out").string(), "--jobs", "1",
                                "--quiet"};
  auto with = [&](std::vector<std::string> extra, const std::string& crash_at) {
    std::vector<std::string> a = args;
    a.insert(a.end(), extra.begin(), extra.end());
    return vpipe(a, with_test_plugins() + (crash_at.empty() ? "" : " VP_TEST_CRASH_AT=" + crash_at));
  };
  ASSERT_EQ(with({}, "item003").exit_code, 99);
  ASSERT_EQ(with({"--resume"}, "item007").exit_code, 99);
  EXPECT_TRUE(fs::exists(dir / "out/results.jsonl.resume"))
      << "the first run's records are kept while the second is partial";
  ASSERT_EQ(with({"--resume"}, "").exit_code, 0);
  std::vector<nlohmann::json> all = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(all.size(), 10u);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(all[i]["item"], item(i));
  std::vector<std::string> processed = lines_of(dir / "out/processed.txt");
  for (int i = 0; i < 10; ++i) {
    long n = std::count(processed.begin(), processed.end(), item(i));
    EXPECT_GE(n, 1) << item(i);
    EXPECT_LE(n, (i == 3 || i == 7) ? 2 : 1) << item(i) << ": only the items a crash interrupted run twice";
  }
  EXPECT_FALSE(fs::exists(dir / "out/results.jsonl.resume"));
}

TEST(Resume, AFreshRunForgetsRecordsKeptForAnEarlierResume) {
  Scratch dir;
  write_pipeline(dir, "  - {id: last, type: test.Fail, in: {value: record.value}, params: {on: \"${fail_on}\"}}\n");
  fs::create_directories(dir / "out");
  std::ofstream(dir / "out/results.jsonl.resume") << R"({"item":"item000","status":"ok","STALE":true})"
                                                  << "\n";
  std::vector<std::string> args{"run", (dir / "p.yaml").string(), "-o", (dir / "out").string(), "--quiet", "--jobs",
                                "1"};
  std::vector<std::string> fresh = args;
  fresh.push_back("--fail-fast");
  ASSERT_EQ(vpipe(fresh, with_test_plugins() + " VP_TEST_FAIL_ON=item002").exit_code, 1);
  args.push_back("--resume");
  ASSERT_EQ(vpipe(args, with_test_plugins()).exit_code, 0);
  std::string results = slurp(dir / "out/results.jsonl");
  EXPECT_EQ(results.find("STALE"), std::string::npos) << results;
}

// A SIGKILL mid-write leaves write_file_atomically's <file>.tmp<pid>.<n>: --resume removes those,
// and only those.
TEST(Resume, TemporariesOfAKilledRunAreRemoved) {
  Scratch dir;
  write_pipeline(dir, "  - {id: last, type: test.Fail, in: {value: record.value}, params: {on: \"${fail_on}\"}}\n");
  std::vector<std::string> args{"run", (dir / "p.yaml").string(), "-o", (dir / "out").string(), "--quiet"};
  ASSERT_EQ(vpipe(args, with_test_plugins()).exit_code, 0);
  fs::create_directories(dir / "out/masks");
  for (const char* name : {"masks/a.png.tmp4242.0", "b.txt.tmp17.3"}) std::ofstream(dir / "out" / name) << "half";
  for (const char* name : {"keep.tmp", "notes.tmp12", "c.tmp1.x"}) std::ofstream(dir / "out" / name) << "mine";
  args.push_back("--resume");
  ASSERT_EQ(vpipe(args, with_test_plugins()).exit_code, 0);
  EXPECT_FALSE(fs::exists(dir / "out/masks/a.png.tmp4242.0"));
  EXPECT_FALSE(fs::exists(dir / "out/b.txt.tmp17.3"));
  for (const char* name : {"keep.tmp", "notes.tmp12", "c.tmp1.x"}) EXPECT_TRUE(fs::exists(dir / "out" / name)) << name;
}

TEST(Resume, FailedItemsRunAgain) {
  Scratch dir;
  write_pipeline(dir, "  - {id: last, type: test.Fail, in: {value: record.value}, params: {on: \"${fail_on}\"}}\n");
  std::vector<std::string> args{"run", (dir / "p.yaml").string(), "-o", (dir / "out").string(), "--quiet"};
  ASSERT_EQ(vpipe(args, with_test_plugins() + " VP_TEST_FAIL_ON=item006").exit_code, 1);
  EXPECT_EQ(read_jsonl(dir / "out/results.jsonl")[6]["status"], "error");
  fs::remove(dir / "out/processed.txt");

  args.push_back("--resume");
  ASSERT_EQ(vpipe(args, with_test_plugins()).exit_code, 0);
  EXPECT_EQ(lines_of(dir / "out/processed.txt"), std::vector<std::string>{item(6)});
  std::vector<nlohmann::json> all = read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(all.size(), 10u);
  EXPECT_EQ(all[6]["status"], "ok");
}

// Results are added to only by the run that made them: another parameter value, or another
// pipeline writing to the same file, is refused naming what differs, and the files stay as they
// were (12 records of one pipeline and 1 of another were mixed).
TEST(Resume, RefusesToAddToResultsOfAnotherRun) {
  Scratch dir;
  write_pipeline(dir, "  - {id: last, type: test.Add, in: {value: record.value}, params: {add: 1}}\n");
  std::vector<std::string> args{"run", (dir / "p.yaml").string(), "-o", (dir / "out").string(), "--quiet"};
  ASSERT_EQ(vpipe(args, with_test_plugins()).exit_code, 0);
  const std::string before = slurp(dir / "out/results.jsonl");

  std::vector<std::string> other = args;
  other.insert(other.end(), {"--resume", "--set", "last.add=5"});
  Result changed = vpipe(other, with_test_plugins());
  EXPECT_EQ(changed.exit_code, 2);
  EXPECT_THAT(changed.err, HasSubstr("--resume: the results in '" + (dir / "out/results.jsonl").string() +
                                     "' come from another run (`last.add` was 1, is 5)"));
  EXPECT_EQ(slurp(dir / "out/results.jsonl"), before);

  write_pipeline(dir, "  - {id: last, type: test.Fail, in: {value: record.value}}\n");
  Result another = vpipe({"run", (dir / "p.yaml").string(), "-o", (dir / "out").string(), "--quiet", "--resume"},
                         with_test_plugins());
  EXPECT_EQ(another.exit_code, 2);
  EXPECT_THAT(another.err, HasSubstr("`last` was test.Add, is test.Fail"));
  EXPECT_EQ(slurp(dir / "out/results.jsonl"), before);

  write_pipeline(dir, "  - {id: last, type: test.Add, in: {value: record.value}, params: {add: 1}}\n");
  args.push_back("--resume");
  Result same = vpipe(args, with_test_plugins());
  EXPECT_EQ(same.exit_code, 0) << same.err;
  EXPECT_EQ(slurp(dir / "out/results.jsonl"), before);
}

}  // namespace
}  // namespace vp::test
