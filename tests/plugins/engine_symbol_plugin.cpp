// A plugin that reaches into the engine (built against its internal headers): the engine is not
// exported to plugins, so this must fail to load with an undefined symbol.
#include <vp/vp.hpp>

#include "pipeline/suggest.hpp"

namespace {
class Suggest final : public vp::Stage {
 public:
  static void declare(vp::Contract& c) { c.doc("Calls vp::engine::closest_match, which plugins cannot see"); }
  void process(vp::Context& ctx) override { ctx.warn(vp::engine::closest_match("Canny", {"edges.Canny"})); }
};
}  // namespace

VP_PLUGIN("engine_symbol", "1.0.0", "Uses an engine-internal function", registrar) {
  registrar.stage<Suggest>("internal.Suggest");
}
