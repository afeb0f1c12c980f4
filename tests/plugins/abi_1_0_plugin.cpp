// A plugin as built against SDK ABI 1.0: its descriptor says minor 0, and it registers a payload
// type without to_image, so it never calls what 1.1 added to the Registrar. A 1.1 host loads it.
#include <vp/vp.hpp>

namespace old {
struct Count {
  int n = 0;
};
inline void to_json(const Count& c, vp::JsonWriter& j) {
  j.begin_object();
  j.field("n", c.n);
  j.end_object();
}
}  // namespace old
VP_PAYLOAD_TYPE(old::Count, "old.Count", "A number, from a plugin built against ABI 1.0");

namespace old {
class MakeCount final : public vp::Stage {
 public:
  static void declare(vp::Contract& c) {
    c.doc("Outputs an old.Count");
    c.output<Count>("count", "n = 1");
  }
  void process(vp::Context& ctx) override { ctx.out("count", Count{1}); }
};
}  // namespace old

namespace {
void register_old(vp::Registrar& r) {
  r.type<old::Count>();
  r.stage<old::MakeCount>("old.MakeCount");
}
}  // namespace

extern "C" __attribute__((visibility("default"))) const VpPluginDescriptor* vp_plugin() {
  static const VpPluginDescriptor d{::vp::kAbiMajor, 0, VP_BUILD_TAG, "old_minor", "1.0.0", "Built against ABI 1.0",
                                    &register_old,   {}};
  return &d;
}
