// Fuzz target: any bytes given to the pipeline reader and validator must produce diagnostics or a
// plan, never a crash, a hang or an escaping exception.
#include <cstddef>
#include <cstdint>
#include <string>

#include "pipeline/document.hpp"
#include "pipeline/validator.hpp"
#include "support/test_stages.hpp"

namespace {
const vp::engine::Registry& registry() {
  static vp::engine::Registry* r = [] {
    auto* reg = new vp::engine::Registry;
    reg->add_plugin("test", "test-stages", &vp::test::register_test_stages);
    return reg;
  }();
  return *r;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  vp::engine::ReadOptions options;
  options.io_placeholders = true;
  options.set["a.add"] = "2";
  vp::engine::Diagnostics diagnostics;
  vp::engine::PipelineDocument doc = vp::engine::parse_pipeline(text, "fuzz.yaml", options, diagnostics);
  auto plan = vp::engine::validate(doc, registry(), diagnostics);
  for (const vp::engine::Diagnostic& d : diagnostics.all()) (void)d.format();
  return plan.has_value() == diagnostics.has_errors() ? 1 : 0;  // a plan exactly when no error
}
