// Example config:
//   - id: templates
//     type: detect.Templates
//     params: {dir: "${templates}"}
//
// The manual's drawings to choose among: every image of a folder is one part's drawing, named by
// the file's stem (dark lines on light). Each is prepared once per run: its outline by ray
// casting, framed for the coarse stage, and its edges framed for the fine one. A drawing with no
// closed outline is left out with a warning naming it; a folder with no usable drawing is an error.
#include <algorithm>
#include <filesystem>
#include <vp/image_files.hpp>
#include <vp/log.hpp>

#include "detector.hpp"
#include "stages.hpp"
#include "template_files.hpp"

namespace vp::detect {

namespace {

namespace fs = std::filesystem;

class Templates final : public Stage {
 public:
  struct Settings {
    std::string dir;
    int ink_threshold = 128;
    int coarse_size = 150, fine_size = 400, channels = 30;
  };

  static void declare(Contract& c) {
    c.doc(
        "Reads a folder of manual drawings, one per part (the file's stem names the part), and prepares each for "
        "detect.Parts: its outline framed for the coarse stage, its lines framed for the fine one.");
    c.once_per_run();
    c.output<PartTemplates>("templates", "The prepared drawings");
    c.required_param("dir", &Settings::dir, "A folder of drawings (.png, .jpg, .pgm, ...), dark lines on light")
        .must_exist(PathKind::folder);
    c.param("ink_threshold", &Settings::ink_threshold, 128, "Grey levels darker than this are lines").range(1, 255);
    c.param("coarse_size", &Settings::coarse_size, 150, "Side of the coarse stage's frame, pixels (the paper: ~150)")
        .range(32, 2048);
    c.param("fine_size", &Settings::fine_size, 400, "Side of the fine stage's frame, pixels (the paper: ~400)")
        .range(32, 4096);
    c.param("channels", &Settings::channels, 30, "Orientation channels of the chamfer fields").range(1, 180);
  }

  void open(const Params& p) override { s_ = p.settings<Settings>(); }

  void process(Context& ctx) override {
    PartTemplates set;
    set.source = s_.dir;
    set.coarse.size = s_.coarse_size;
    set.fine.size = s_.fine_size;
    set.coarse.channels = set.fine.channels = s_.channels;
    std::vector<fs::path> files;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(s_.dir, ec)) {
      if (e.is_regular_file(ec) && fdcm::is_image_file(e.path())) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
      try {
        const cv::Mat gray = decode_image_file(file.string(), ReadMode::grayscale);
        if (gray.empty()) throw Error("cannot decode it: the file is corrupt, truncated or not an image");
        set.templates.push_back(
            frame_template(file.stem().string(), file.string(), drawing_shape(gray, s_.ink_threshold), set));
      } catch (const Error& e) {
        set.skipped.push_back(file.string() + ": " + e.what());
        log_warning("detect.Templates: left out drawing '" + file.string() + "': " + e.what());
      }
    }
    if (set.templates.empty()) {
      std::string why = files.empty() ? " (it holds no image file)" : "";
      for (const std::string& s : set.skipped) why += "\n  " + s;
      throw Error("no usable drawing in '" + s_.dir + "'" + why);
    }
    ctx.out("templates", std::move(set));
  }

 private:
  Settings s_;
};

}  // namespace

void register_templates(Registrar& r) { r.stage<Templates>("detect.Templates"); }

}  // namespace vp::detect
