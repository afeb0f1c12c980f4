#pragma once
// In-process helpers: a registry holding the test stages (and no plugin files), and one-call
// parse + validate + run of pipeline text.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "pipeline/document.hpp"
#include "pipeline/validator.hpp"
#include "registry/registry.hpp"
#include "run/runner.hpp"
#include "support/test_stages.hpp"

namespace vp::test {

inline engine::Registry& test_registry() {
  static engine::Registry* registry = [] {
    auto* r = new engine::Registry;
    r->add_plugin("test", "test-stages", &register_test_stages);
    return r;
  }();
  return *registry;
}

struct Checked {
  engine::Diagnostics diagnostics;
  std::optional<engine::Plan> plan;

  // Every diagnostic as "line:col: message" for matching in tests.
  std::string text() const {
    std::string out;
    for (const engine::Diagnostic& d : diagnostics.all()) out += d.format() + "\n";
    return out;
  }
};

inline Checked check(const std::string& yaml, const engine::ReadOptions& options = {}) {
  Checked c;
  engine::PipelineDocument doc = engine::parse_pipeline(yaml, "t.yaml", options, c.diagnostics);
  c.plan = engine::validate(doc, test_registry(), c.diagnostics);
  if (c.diagnostics.has_errors()) c.plan.reset();
  return c;
}

// What test.Collect received in the last run, in order.
inline std::vector<Collected> collected() {
  std::lock_guard lock(counters().mutex);
  return counters().collected;
}

inline engine::RunConfig jobs(int n) {
  engine::RunConfig c;
  c.jobs = n;
  return c;
}

inline engine::RunSummary run(const std::string& yaml, engine::RunConfig config = {}) {
  Checked c = check(yaml);
  if (!c.plan) throw Error("invalid test pipeline:\n" + c.text());
  counters().reset();
  return engine::run_plan(*c.plan, config);
}

}  // namespace vp::test
