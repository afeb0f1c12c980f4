// vp_detection_table [--require-accuracy A] [--require-rejection R] RESULTS.jsonl [RESULTS.jsonl ...]
//
// Scores detect_parts runs on query sets named <part>_<k> (as render_query_sets.yaml names them),
// in the form of paper 000's Tables I and II: per part, the share of sets decided right, the mean
// robustness and the detector's time per set, for each results file side by side. A set whose
// part is no decision's template (a distractor) is right when it comes out `unknown`; the last
// rows count false decisions. With --require-*, exits 3 when the first file's share of part sets
// decided right is under A, or its share of distractor sets answered unknown under R (a gate for
// tests and CI).
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

struct Tally {
  int right = 0, sets = 0;
  double robustness = 0, ms = 0;
  int timed = 0, robust = 0;
};

struct Run {
  std::string file, mode;
  std::map<std::string, Tally> parts;  // by true part; distractors by name too
  std::set<std::string> templates;
  int errors = 0;
};

std::string truth_of(const std::string& item) { return std::regex_replace(item, std::regex("_[0-9]+$"), ""); }

Run read_run(const std::string& file) {
  Run run{file, "", {}, {}, 0};
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read '" + file + "'");
  std::vector<nlohmann::json> records;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) records.push_back(nlohmann::json::parse(line));
  }
  for (const auto& r : records) {
    if (r.value("status", "") != "ok") continue;
    const auto& d = r["outputs"]["detection"];
    run.mode = d.value("mode", "");
    for (const auto& c : d["candidates"]) run.templates.insert(c.value("part", ""));
    run.templates.insert(d.value("nearest", ""));
  }
  for (const auto& r : records) {
    const std::string truth = truth_of(r.value("item", ""));
    Tally& t = run.parts[truth];
    ++t.sets;
    if (r.value("status", "") != "ok") {
      ++run.errors;
      continue;
    }
    const auto& d = r["outputs"]["detection"];
    const std::string part = d.value("part", "");
    const bool known = run.templates.count(truth) > 0;
    if (part == (known ? truth : std::string("unknown"))) ++t.right;
    if (d["robustness"].is_number()) {
      t.robustness += d["robustness"].get<double>();
      ++t.robust;
    }
    if (r.contains("timings_ms") && r["timings_ms"].contains("detect")) {
      t.ms += r["timings_ms"]["detect"].get<double>();
      ++t.timed;
    }
  }
  return run;
}

}  // namespace

int main(int argc, char** argv) {
  double require_accuracy = 0, require_rejection = 0;
  std::vector<Run> runs;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if ((a == "--require-accuracy" || a == "--require-rejection") && i + 1 < argc) {
        (a == "--require-accuracy" ? require_accuracy : require_rejection) = std::stod(argv[++i]);
      } else {
        runs.push_back(read_run(a));
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vp_detection_table: %s\n", e.what());
    return 1;
  }
  if (runs.empty()) {
    std::fprintf(stderr,
                 "usage: vp_detection_table [--require-accuracy A] [--require-rejection R] RESULTS.jsonl ...\n");
    return 2;
  }
  std::set<std::string> names;
  for (const Run& r : runs) {
    for (const auto& [name, tally] : r.parts) names.insert(name);
  }
  std::printf("%-18s", "part");
  for (const Run& r : runs)
    std::printf(" | %-36s", (r.mode == "direct" ? "direct (Table I)" : "candidates (Table II)"));
  std::printf("\n%-18s", "");
  for (std::size_t i = 0; i < runs.size(); ++i) std::printf(" | %-13s %-10s %-10s", "right", "robustness", "ms/set");
  std::printf("\n");
  auto row = [&](const std::string& label, auto pick) {
    std::printf("%-18s", label.c_str());
    for (const Run& r : runs) {
      Tally t = pick(r);
      if (t.sets == 0) {
        std::printf(" | %-36s", "-");
        continue;
      }
      char right[32];
      std::snprintf(right, sizeof right, "%d/%d %3.0f%%", t.right, t.sets, 100.0 * t.right / t.sets);
      std::printf(" | %-13s %-10.3f %-10.1f", right, t.robust ? t.robustness / t.robust : 0.0,
                  t.timed ? t.ms / t.timed : 0.0);
    }
    std::printf("\n");
  };
  auto sum_of = [](const Run& r, bool distractors) {
    Tally all;
    for (const auto& [name, t] : r.parts) {
      if ((r.templates.count(name) == 0) != distractors) continue;
      all.right += t.right, all.sets += t.sets, all.robustness += t.robustness, all.robust += t.robust;
      all.ms += t.ms, all.timed += t.timed;
    }
    return all;
  };
  for (const std::string& name : names) {
    if (runs.front().templates.count(name) == 0) continue;
    row(name, [&](const Run& r) { return r.parts.count(name) ? r.parts.at(name) : Tally{}; });
  }
  row("all parts", [&](const Run& r) { return sum_of(r, false); });
  row("distractors", [&](const Run& r) { return sum_of(r, true); });
  for (const Run& r : runs) {
    const Tally d = sum_of(r, true);
    std::printf("%s: %d of %d distractor sets falsely decided as a part; %d sets failed\n", r.file.c_str(),
                d.sets - d.right, d.sets, r.errors);
  }
  const Tally parts = sum_of(runs.front(), false), distractors = sum_of(runs.front(), true);
  const double accuracy = parts.sets ? static_cast<double>(parts.right) / parts.sets : 0;
  const double rejection = distractors.sets ? static_cast<double>(distractors.right) / distractors.sets : 1;
  if (accuracy < require_accuracy || rejection < require_rejection) {
    std::fprintf(stderr,
                 "vp_detection_table: %s: accuracy %.3f (required %.3f), distractors rejected %.3f (required %.3f)\n",
                 runs.front().file.c_str(), accuracy, require_accuracy, rejection, require_rejection);
    return 3;
  }
  return 0;
}
