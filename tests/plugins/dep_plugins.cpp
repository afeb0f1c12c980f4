// Two plugins sharing a payload type: the provider declares dep.Thing, the consumer only uses it.
// The consumer's file sorts (and loads) first, so registering it needs the provider's type.
#include <vp/vp.hpp>

namespace dep {
struct Thing {
  int n = 0;
};
inline void to_json(const Thing& t, vp::JsonWriter& j) {
  j.begin_object();
  j.field("n", t.n);
  j.end_object();
}
}  // namespace dep
VP_PAYLOAD_TYPE(dep::Thing, "dep.Thing", "A number, in a plugin-defined type");

namespace {
#if defined(VP_DEP_PROVIDER)
class Make final : public vp::Stage {
 public:
  static void declare(vp::Contract& c) {
    c.doc("Makes a dep.Thing");
    c.output<dep::Thing>("thing", "n = 7");
  }
  void process(vp::Context& ctx) override { ctx.out("thing", dep::Thing{7}); }
};
#else
class Use final : public vp::Stage {
 public:
  static void declare(vp::Contract& c) {
    c.doc("Reads a dep.Thing");
    c.input<dep::Thing>("thing", "any thing");
    c.output<vp::Measurements>("value", "v = n");
  }
  void process(vp::Context& ctx) override {
    ctx.out("value", vp::Measurements{}.add("v", ctx.in<dep::Thing>("thing").n));
  }
};
#endif
}  // namespace

#if defined(VP_DEP_PROVIDER)
VP_PLUGIN("b_provider", "1.0.0", "Declares dep.Thing", registrar) {
  registrar.type<dep::Thing>();
  registrar.stage<Make>("dep.Make");
}
#else
VP_PLUGIN("a_consumer", "1.0.0", "Uses dep.Thing", registrar) { registrar.stage<Use>("dep.Use"); }
#endif
