// Example config:
//   sinks:
//     - type: fdcm.SegmentFileWriter
//       in: {lines: lines.lines}
//       params: {dir: "${output}/templates"}
//
// Writes each successful item's line segments as a line-segment template file,
// <dir>/<item><suffix>.txt, in the format fdcm.Templates reads (the reference demo's): a folder of
// drawings becomes a folder of templates. Each file is written atomically.
#include <vp/files.hpp>

#include "stages.hpp"
#include "template_files.hpp"

namespace vp::fdcm {

namespace {

class SegmentFileWriter final : public Sink {
 public:
  struct Settings {
    std::string dir, suffix;
  };

  static void declare(Contract& c) {
    c.doc(
        "Writes each successful item's line segments to <dir>/<item><suffix>.txt as a line-segment template (width "
        "height / count / x1 y1 x2 y2 per line), which fdcm.Templates reads back.");
    c.input<LineSet>("lines", "The segments (e.g. lines.Fit's), with their image size");
    c.required_param("dir", &Settings::dir, "Output folder (created if missing)");
    c.param("suffix", &Settings::suffix, "", "Appended to the item's name");
  }

  void open(const Params& p, const RunOptions&) override { s_ = p.settings<Settings>(); }

  void write(const Context& ctx, const ItemReport& report) override {
    if (report.status != ItemStatus::ok) return;
    const LineSet& lines = ctx.in<LineSet>("lines");
    if (std::string problem = line_set_problem(lines); !problem.empty()) throw Error(problem);
    if (lines.segments.empty())
      throw Error("item '" + report.item.key + "' has no line segments: no template to write");
    write_file_atomically(path_inside(s_.dir, report.item.key + s_.suffix + ".txt"), segment_file_text(lines));
  }

 private:
  Settings s_;
};

}  // namespace

void register_segment_file_writer(Registrar& r) { r.sink<SegmentFileWriter>("fdcm.SegmentFileWriter"); }

}  // namespace vp::fdcm
