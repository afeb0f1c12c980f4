// Example config:
//   - id: slice
//     type: voxel.Slice
//     in: {grid: hull.grid}
//     params: {axis: z, at: 0.5, scale: 4}
//
// One slice of a voxel grid as a picture (grid_slice.hpp), for io.ImageWriter or a tap: what the
// views' features put where.
#include "grid_slice.hpp"
#include "stages.hpp"

namespace vp::voxel {

namespace {

class Slice final : public Stage {
 public:
  struct Settings {
    int axis = 2, channel = 0, scale = 4;
    double at = 0.5, low = 0, high = 1;
  };

  static void declare(Contract& c) {
    c.doc(
        "A slice of a voxel grid as a colour picture (viridis from `low` to `high`; voxels no view saw are black), "
        "normal to x, y or z at a fraction of the grid.");
    c.input<VoxelGrid>("grid", "The grid");
    c.output<Image>("image", "The slice, `scale` pixels per voxel");
    c.choice("axis", &Settings::axis, 2, {{"x", 0}, {"y", 1}, {"z", 2}}, "The axis the slice is normal to");
    c.param("at", &Settings::at, 0.5, "Where along that axis, 0..1 of the grid").range(0.0, 1.0);
    c.param("channel", &Settings::channel, 0, "The channel shown").range(0, 65535);
    c.param("low", &Settings::low, 0.0, "The value shown darkest");
    c.param("high", &Settings::high, 1.0, "The value shown brightest");
    c.param("scale", &Settings::scale, 4, "Pixels per voxel").range(1, 64);
    c.rule<Settings>("high exceeds low", [](const Settings& s) -> ParamProblem {
      if (!(s.high > s.low)) return {"high", "must exceed low"};
      return {};
    });
  }

  void open(const Params& p) override {
    const Settings s = p.settings<Settings>();
    ss_ = {s.axis, s.at, s.channel, s.low, s.high, s.scale};
  }

  void process(Context& ctx) override {
    try {
      ctx.out("image", Image{grid_slice(ctx.in<VoxelGrid>("grid"), ss_)});
    } catch (const Error& e) {
      throw Error(std::string("voxel.Slice: ") + e.what());
    }
  }

 private:
  SliceSettings ss_;
};

}  // namespace

void register_slice(Registrar& r) { r.stage<Slice>("voxel.Slice"); }

}  // namespace vp::voxel
