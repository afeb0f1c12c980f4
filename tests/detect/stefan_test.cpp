// The STEFAN chair (../shared/data/ikea/Chair/stefan): every labelled single part's drawing is cut
// out of its manual page by its mask (image.CutOut), each part mesh is rendered as photo query
// sets (render_query_sets.yaml, y up), and detect_parts.yaml says which drawing each set shows. A
// decision is right when the drawing's label lists the set's part among its equivalent parts.
// Prints accuracy per part and the confusions, and asserts the floor measured when this was
// written (see docs/detection.md). Runs under xvfb-run (ctest wraps it).
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <set>

#include "support/cli.hpp"
#include "support/real_data.hpp"
#include "support/stefan.hpp"

namespace vp::test {
namespace {

struct Drawing {
  std::string name;                  // the template's name: <step>_<hex>
  std::set<std::string> equivalent;  // parts it counts as
};

TEST(Stefan, EachPartMeshIsMatchedToItsManualDrawing) {
  REQUIRE_STEFAN_AND_DISPLAY();
  const fs::path stefan = stefan_dir();
  const nlohmann::json labels = nlohmann::json::parse(slurp(stefan / "labels.json"));
  Scratch dir;
  const fs::path templates = dir / "drawings";
  fs::create_directories(templates);
  std::map<std::string, Drawing> drawings;
  int n = 0;
  for (const nlohmann::json& label : labels) {
    if (label["group"].get<bool>()) continue;  // a drawing of several parts together is no part's
    Drawing d{std::to_string(label["step"].get<int>()) + "_" + label["hex"].get<std::string>(), {}};
    for (const auto& p : label["equivalent_parts"]) d.equivalent.insert(p.get<std::string>());
    cut_out(stefan, label, dir / ("cut" + std::to_string(n++)), templates, d.name);
    drawings[d.name] = d;
  }
  ASSERT_GE(drawings.size(), 6u);

  const std::string source = VP_SOURCE_DIR;
  // Under the sanitizers the rendering run checks no leaks: Mesa's GL driver leaves allocations at exit.
  const std::string no_leak_check = "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\"";
  Result r = vpipe({"run", source + "/pipelines/render_query_sets.yaml", "-i", (stefan / "parts").string(), "-o",
                    (dir / "queries").string(), "--set", "copies=2", "--set", "up=y", "-q"},
                   no_leak_check);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = vpipe({"run", source + "/pipelines/detect_parts.yaml", "-i", (dir / "queries").string(), "--set",
             "templates=" + templates.string(), "-o", (dir / "detect").string(), "-q"});
  ASSERT_LE(r.exit_code, 1) << r.err;

  std::map<std::string, std::pair<int, int>> per_part;  // part -> right, sets
  std::map<std::string, int> confusions;
  int right = 0, sets = 0;
  for (const nlohmann::json& rec : read_jsonl(dir / "detect/results.jsonl")) {
    const std::string item = rec["item"];
    const std::string part = item.substr(0, item.rfind('_'));
    ++sets;
    ++per_part[part].second;
    std::string decided = rec["status"] == "ok" ? rec["outputs"]["detection"]["part"].get<std::string>() : "error";
    const bool ok = drawings.count(decided) && drawings[decided].equivalent.count(part);
    if (ok) {
      ++right;
      ++per_part[part].first;
    } else {
      ++confusions[part + " -> " + decided];
    }
  }
  std::printf("STEFAN: %d of %d query sets matched to a drawing of their part\n", right, sets);
  for (const auto& [part, tally] : per_part) std::printf("  part %s: %d/%d\n", part.c_str(), tally.first, tally.second);
  for (const auto& [what, count] : confusions) std::printf("  confusion %s: %d\n", what.c_str(), count);
  EXPECT_EQ(sets, 12);
  EXPECT_GE(right, VP_STEFAN_FLOOR) << "under the floor measured when the detector was written";
}

}  // namespace
}  // namespace vp::test
