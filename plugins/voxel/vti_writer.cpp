// Example config:
//   sinks:
//     - type: voxel.VtiWriter
//       in: {grid: state.evidence}
//       params: {dir: "${output}"}
//
// Writes each successful item's whole voxel grid as <dir>/<item>_grid.vti (VTK image data, which
// ParaView opens as a volume): every channel and the views that saw each voxel. Atomic, so an
// interrupted run leaves no truncated file.
#include "stages.hpp"
#include "surface.hpp"

namespace vp::voxel {

namespace {

class VtiWriter final : public Sink {
 public:
  struct Settings {
    std::string dir;
  };

  static void declare(Contract& c) {
    c.doc(
        "Writes each item's voxel grid as <dir>/<item>_grid.vti (VTK image data: the point arrays 'feature', one "
        "component per channel, and 'seen'), in world units.");
    c.input<VoxelGrid>("grid", "The grid");
    c.required_param("dir", &Settings::dir, "Output folder (created if missing)");
  }

  void open(const Params& p, const RunOptions&) override { s_ = p.settings<Settings>(); }

  void write(const Context& ctx, const ItemReport& report) override {
    if (report.status != ItemStatus::ok) return;
    write_vti(ctx.in<VoxelGrid>("grid"), path_inside(s_.dir, report.item.key + "_grid.vti"));
  }

 private:
  Settings s_;
};

}  // namespace

void register_vti_writer(Registrar& r) { r.sink<VtiWriter>("voxel.VtiWriter"); }

}  // namespace vp::voxel
