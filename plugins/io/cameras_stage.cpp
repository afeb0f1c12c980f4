// Example config:
//   - id: cameras
//     type: io.Cameras
//     params: {file: "${cameras}"}          # dinoSR_par.txt, scene_camera.json or cameras.yaml
//
// A rig's calibrated cameras, once per run (cameras_file.hpp): K and the world-to-camera R, t per
// view, validated, for the stages that back-project views into a shared 3D grid.
#include "cameras_file.hpp"
#include "stages.hpp"

namespace vp::io {

namespace {

class CamerasSource final : public Stage {
 public:
  struct Settings {
    std::string file;
    CameraFormat format = CameraFormat::automatic;
  };

  static void declare(Contract& c) {
    c.doc(
        "A rig's calibrated cameras, once per run: K and the world-to-camera pose R, t of each view, from a "
        "Middlebury *_par.txt, a BOP scene_camera.json or a YAML file (cameras: [{view, K: [9], R: [9], t: [3]}]); "
        "views are named by their image file's stem.");
    c.once_per_run();
    c.output<Cameras>("cameras", "One camera per view");
    c.required_param("file", &Settings::file, "The camera file").must_exist(PathKind::file);
    c.choice("format", &Settings::format, CameraFormat::automatic,
             {{"auto", CameraFormat::automatic},
              {"middlebury", CameraFormat::middlebury},
              {"bop", CameraFormat::bop},
              {"yaml", CameraFormat::yaml}},
             "The file's format; auto: by its name (*.txt Middlebury, *.json BOP, *.yaml YAML)");
  }

  void open(const Params& p) override { s_ = p.settings<Settings>(); }

  void process(Context& ctx) override {
    Cameras cameras = read_cameras(s_.file, s_.format);
    log_info("io.Cameras: " + std::to_string(cameras.cameras.size()) + " cameras from " + s_.file);
    ctx.out("cameras", std::move(cameras));
  }

 private:
  Settings s_;
};

}  // namespace

void register_cameras(Registrar& r) { r.stage<CamerasSource>("io.Cameras"); }

}  // namespace vp::io
