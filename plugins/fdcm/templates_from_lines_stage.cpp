// Example config:
//   - id: drawing
//     type: io.ImageFile
//     params: {path: "${drawing}", mode: grayscale}
//   - {id: drawing_edges, type: edges.FromLineArt, in: {image: drawing.image}}
//   - {id: drawing_lines, type: lines.Fit, in: {edges: drawing_edges.edges}}
//   - id: templates
//     type: fdcm.TemplatesFromLines
//     in: {lines: drawing_lines.lines}
//     params: {name: chair_leg}
//
// A template set of one template from line segments another stage made: a drawing cut out of a
// manual page, prepared by a chain of stages instead of read from a file. Fed by once-per-run
// stages it runs once per run too, like fdcm.Templates.
#include "stages.hpp"

namespace vp::fdcm {

namespace {

class TemplatesFromLinesStage final : public Stage {
 public:
  struct Settings {
    std::string name = "template", part;
  };

  static void declare(Contract& c) {
    c.doc(
        "A template set of one template from line segments made by other stages (a drawing cut out of a page, "
        "prepared by a chain of stages); once per run when its input is.");
    c.input<LineSet>("lines", "The template's segments, in its own pixel frame, with its image size");
    c.output<TemplateSet>("templates", "One template");
    c.param("name", &Settings::name, "template", "The template's name, as detections report it");
    c.param("part", &Settings::part, "", "The part it shows, if any");
  }

  void open(const Params& p) override { s_ = p.settings<Settings>(); }

  void process(Context& ctx) override {
    const LineSet& lines = ctx.in<LineSet>("lines");
    if (std::string problem = line_set_problem(lines); !problem.empty()) throw Error(problem);
    if (lines.segments.empty()) throw Error("the template '" + s_.name + "' has no line segments: nothing to match");
    TemplateSet set;
    LineTemplate t;
    t.lines = lines;
    t.name = s_.name;
    t.part = s_.part;
    t.file = "(made by the pipeline)";
    set.source = "the pipeline's stages";
    set.templates.push_back(std::move(t));
    ctx.out("templates", std::move(set));
  }

 private:
  Settings s_;
};

}  // namespace

void register_templates_from_lines(Registrar& r) { r.stage<TemplatesFromLinesStage>("fdcm.TemplatesFromLines"); }

}  // namespace vp::fdcm
