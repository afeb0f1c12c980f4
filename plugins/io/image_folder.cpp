// Example config:
//   source:
//     type: io.ImageFolder
//     params: {dir: "${input}", pattern: "*.png;*.jpg", recursive: true, group: "(.*)_cam[0-9]"}
//
// Lists the images of a folder, sorted by path, as the run's items: one item per image, or, with
// `group`, one item per set of views whose file names share the regex's first capture group.
#include <fnmatch.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include "stages.hpp"

namespace vp::io {

namespace fs = std::filesystem;

int imread_flags(const std::string& mode) {
  if (mode == "grayscale") return cv::IMREAD_GRAYSCALE;
  if (mode == "unchanged") return cv::IMREAD_UNCHANGED;
  return cv::IMREAD_COLOR;
}

Image read_image(const std::string& path, const std::string& view, int flags) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw Error("image file '" + path + "' does not exist");
  cv::Mat pixels = cv::imread(path, flags);
  if (pixels.empty()) throw Error("cannot decode image '" + path + "': the file is corrupt, truncated or not an image");
  return Image{std::move(pixels), path, view};
}

namespace {

std::vector<std::string> split_patterns(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream s(list);
  for (std::string p; std::getline(s, p, ';');) {
    if (!p.empty()) out.push_back(p);
  }
  return out;
}

class ImageFolder final : public Source {
 public:
  static void declare(Contract& c) {
    c.doc("Lists the images of a folder (sorted by path) as the run's items and reads each one.");
    c.output<Image>("image", "The item's first (or only) view");
    c.output<ImageSet>("views", "All of the item's views, in file-name order");
    c.required_param("dir", ParamType::string, "Folder to read images from");
    c.param("pattern", "*.png;*.jpg;*.jpeg;*.pgm;*.ppm;*.pbm;*.bmp;*.tif;*.tiff;*.webp",
            "File-name globs separated by ';' (case-insensitive)");
    c.param("recursive", false, "Also list the images of subfolders");
    c.param("group", "",
            "Regex over the file's path without extension; files sharing the first capture group form one "
            "multi-view item (e.g. (.*)_cam[0-9]). Empty: one item per file");
    c.param("mode", "color", "How images are read: color (8-bit BGR), grayscale (8-bit) or unchanged")
        .one_of(kReadModes);
  }

  void open(const Params& p) override {
    dir_ = p.get<std::string>("dir");
    patterns_ = split_patterns(p.get<std::string>("pattern"));
    recursive_ = p.get<bool>("recursive");
    flags_ = imread_flags(p.get<std::string>("mode"));
    group_text_ = p.get<std::string>("group");
    if (!group_text_.empty()) {
      try {
        group_ = std::regex(group_text_);
      } catch (const std::regex_error& e) {
        throw Error("parameter 'group': '" + group_text_ + "' is not a valid regular expression: " + e.what());
      }
      if (group_->mark_count() < 1)
        throw Error("parameter 'group': '" + group_text_ + "' needs a capture group (...) naming the item");
    }
  }

  std::vector<ItemSpec> enumerate() override {
    std::error_code ec;
    if (!fs::is_directory(dir_, ec)) throw Error("input folder '" + dir_ + "' does not exist or is not a folder");
    std::vector<std::string> files = list_files();
    if (files.empty()) {
      throw Error("no images matching '" + join(patterns_) + "' in '" + dir_ + "'" +
                  (recursive_ ? "" : " (set recursive: true to search subfolders)"));
    }
    return group_ ? grouped(files) : one_per_file(files);
  }

  void process(Context& ctx) override {
    ImageSet set;
    for (const View& v : ctx.item().views) set.views.push_back(read_image(v.path, v.name, flags_));
    ctx.out("image", set.views.front());
    ctx.out("views", std::move(set));
  }

 private:
  // Paths relative to dir_ (as reached, so a symlinked folder stays under dir_), sorted.
  std::vector<std::string> list_files() const {
    std::vector<std::string> files;
    auto consider = [&](const fs::directory_entry& e) {
      std::error_code ec;
      if (!e.is_regular_file(ec)) return;
      std::string name = e.path().filename().string();
      for (const std::string& p : patterns_) {
        if (::fnmatch(p.c_str(), name.c_str(), FNM_CASEFOLD) == 0) {
          files.push_back(e.path().lexically_relative(dir_).generic_string());
          return;
        }
      }
    };
    auto options = fs::directory_options::skip_permission_denied | fs::directory_options::follow_directory_symlink;
    if (recursive_) {
      // Symlinked folders are followed, but each real folder once, so a link loop ends.
      std::set<fs::path> seen{fs::canonical(dir_)};
      for (auto it = fs::recursive_directory_iterator(dir_, options); it != fs::recursive_directory_iterator(); ++it) {
        std::error_code ec;
        if (it->is_directory(ec) && !seen.insert(fs::canonical(it->path(), ec)).second) {
          it.disable_recursion_pending();
          continue;
        }
        consider(*it);
      }
    } else {
      for (const auto& e : fs::directory_iterator(dir_, options)) consider(e);
    }
    std::sort(files.begin(), files.end());
    return files;
  }

  static std::string stem_of(const std::string& relative) {
    fs::path p(relative);
    return (p.parent_path() / p.stem()).generic_string();
  }

  View view_of(const std::string& relative) const {
    return View{fs::path(relative).stem().string(), (fs::path(dir_) / relative).string()};
  }

  // Keys are paths without extension; where two files differ only by extension they keep it.
  std::vector<ItemSpec> one_per_file(const std::vector<std::string>& files) const {
    std::map<std::string, int> uses;
    for (const std::string& f : files) ++uses[stem_of(f)];
    std::vector<ItemSpec> items;
    for (const std::string& f : files) {
      std::string key = uses[stem_of(f)] > 1 ? f : stem_of(f);
      items.push_back(ItemSpec{key, {view_of(f)}});
    }
    return items;
  }

  std::vector<ItemSpec> grouped(const std::vector<std::string>& files) const {
    std::map<std::string, ItemSpec> groups;
    std::vector<std::string> unmatched;
    for (const std::string& f : files) {
      std::smatch m;
      std::string stem = stem_of(f);
      if (!std::regex_match(stem, m, *group_) || m[1].length() == 0) {
        unmatched.push_back(f);
        continue;
      }
      ItemSpec& item = groups[m[1].str()];
      item.key = m[1].str();
      item.views.push_back(view_of(f));
    }
    if (!unmatched.empty()) {
      log_warning("io.ImageFolder: " + std::to_string(unmatched.size()) + " file(s) in '" + dir_ +
                  "' do not match group '" + group_text_ + "' and are skipped (first: '" + unmatched.front() + "')");
    }
    std::vector<ItemSpec> items;
    for (auto& [key, item] : groups) items.push_back(std::move(item));
    if (items.empty()) throw Error("no file name in '" + dir_ + "' matches group '" + group_text_ + "'");
    return items;
  }

  static std::string join(const std::vector<std::string>& parts) {
    std::string out;
    for (const std::string& p : parts) out += (out.empty() ? "" : ";") + p;
    return out;
  }

  std::string dir_;
  std::vector<std::string> patterns_;
  bool recursive_ = false;
  int flags_ = cv::IMREAD_COLOR;
  std::string group_text_;
  std::optional<std::regex> group_;
};

}  // namespace

void register_image_folder(Registrar& r) { r.source<ImageFolder>("io.ImageFolder"); }

}  // namespace vp::io
