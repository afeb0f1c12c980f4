// Example config:
//   - id: templates
//     type: fdcm.Templates
//     params: {path: "${template}"}
//
// Loads the template set once per run: a line-segment file, an image of a line drawing, a folder
// of either, or a manifest with metadata (see template_files.hpp and docs/fdcm.md).
#include "stages.hpp"
#include "template_files.hpp"

namespace vp::fdcm {

namespace {

class TemplatesStage final : public Stage {
 public:
  struct Settings {
    std::string path;
    double min_length = 5, max_gap = 2, tolerance = 1;
    int ink_threshold = 128;
  };

  static void declare(Contract& c) {
    c.doc(
        "Loads templates once per run: .txt line-segment files (width height / count / x1 y1 x2 y2 per line), images "
        "of line drawings (lines fitted), a folder of them, or a .yaml/.json manifest with name, part, theta, phi, psi "
        "per template.");
    c.output<TemplateSet>("templates", "The templates as line segments with their metadata");
    c.required_param("path", &Settings::path, "A template file, a folder of them, or a .yaml/.json manifest")
        .must_exist(PathKind::file_or_folder);
    c.param("min_length", &Settings::min_length, 5.0, "Image templates: shortest segment kept, pixels").range(0.0, 1e4);
    c.param("max_gap", &Settings::max_gap, 2.0, "Image templates: widest gap bridged within a segment, pixels")
        .range(0.0, 1e3);
    c.param("tolerance", &Settings::tolerance, 1.0,
            "Image templates: farthest a line pixel may lie from its segment, pixels")
        .range(0.1, 100.0);
    c.param("ink_threshold", &Settings::ink_threshold, 128,
            "Image templates: grey level that separates ink from paper (darker lines on a light page, or brighter on "
            "a dark one); colour drawings whose lines are lighter than mid-grey need it higher")
        .range(1, 254);
    c.once_per_run();
  }

  void open(const Params& p) override { s_ = p.settings<Settings>(); }

  void process(Context& ctx) override {
    const TemplateLoadSettings load{{s_.min_length, s_.max_gap, s_.tolerance}, s_.ink_threshold};
    TemplateSet set = load_templates(s_.path, load);
    for (const std::string& w : set.warnings) ctx.warn(w);
    ctx.out("templates", std::move(set));
  }

 private:
  Settings s_;
};

}  // namespace

void register_templates(Registrar& r) { r.stage<TemplatesStage>("fdcm.Templates"); }

}  // namespace vp::fdcm
