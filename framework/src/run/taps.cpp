#include "run/taps.hpp"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <vp/files.hpp>
#include <vp/types/image.hpp>

#include "pipeline/suggest.hpp"
#include "run/item_state.hpp"
#include "util/join.hpp"

namespace vp::engine {
namespace fs = std::filesystem;

namespace {

std::string outputs_text(const std::vector<std::string>& names) {
  return names.empty() ? "it has no outputs" : "its outputs: " + join(names);
}

void write_tap(const Tap& tap, const ItemState& item) {
  // Keys of recursive folder sources hold '/': they become subfolders, but never leave the folder.
  fs::path name = item.spec.key + ".png";
  if (name.is_absolute() || std::any_of(name.begin(), name.end(), [](const fs::path& part) { return part == ".."; })) {
    throw Error("item name '" + item.spec.key + "' would write outside '" + tap.dir.string() + "'");
  }
  cv::Mat image;
  tap.draw(item.values[static_cast<std::size_t>(tap.slot)].raw(), image);
  if (image.empty()) throw Error("nothing was drawn");
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    throw Error("to_image drew " + std::to_string(image.channels()) + " channel(s) of " + depth_name(image.depth()) +
                "; it must draw 8U with 1 or 3 channels");
  }
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes)) throw Error("cannot encode the drawing as PNG");
  write_file_atomically(tap.dir / name, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace

std::vector<Tap> resolve_taps(const Plan& plan, const Registry& registry, const std::vector<std::string>& specs,
                              const fs::path& dir, Diagnostics& diagnostics) {
  std::vector<Tap> taps;
  for (const std::string& spec : specs) {
    auto error = [&](std::string stage, const std::string& message) {
      diagnostics.error({plan.file, 0, 0}, std::move(stage), "--tap '" + spec + "': " + message);
    };
    std::size_t dot = spec.find('.');  // ids have no dots, so the first one ends the id
    if (dot == std::string::npos || dot == 0 || dot + 1 == spec.size()) {
      error("", "expected STAGE.PORT, a stage id and one of its outputs (for example 'source.image')");
      continue;
    }
    std::string id = spec.substr(0, dot), port = spec.substr(dot + 1);
    auto node = std::find_if(plan.nodes.begin(), plan.nodes.end(), [&](const PlanNode& n) { return n.id == id; });
    if (node == plan.nodes.end()) {
      if (std::any_of(plan.sinks.begin(), plan.sinks.end(), [&](const PlanNode& n) { return n.id == id; })) {
        error("", "'" + id + "' is a sink, and sinks have no outputs");
      } else {
        std::vector<std::string> ids;
        for (const PlanNode& n : plan.nodes) ids.push_back(n.id);
        error("", "no stage '" + id + "'" + did_you_mean(id, ids));
      }
      continue;
    }
    auto out =
        std::find_if(node->outputs.begin(), node->outputs.end(), [&](const PortBinding& b) { return b.port == port; });
    if (out == node->outputs.end()) {
      std::vector<std::string> names;
      for (const PortBinding& b : node->outputs) names.push_back(b.port);
      error(node->label(), "no output '" + port + "'" + did_you_mean(port, names) + " (" + outputs_text(names) + ")");
      continue;
    }
    const std::string& type = plan.slot_types[static_cast<std::size_t>(out->slot)];
    const TypeEntry* entry = registry.find_type(type);
    if (entry == nullptr || entry->draw == nullptr) {
      error(node->label(), "output '" + port + "' carries " + type +
                               ", which cannot be drawn (drawable types: " + join(registry.drawable_types()) + ")");
      continue;
    }
    if (std::any_of(taps.begin(), taps.end(), [&](const Tap& t) { return t.name == spec; })) continue;
    taps.push_back({spec, static_cast<std::size_t>(node - plan.nodes.begin()), out->slot, entry->draw, dir / spec});
  }
  return taps;
}

void make_tap_folders(const std::vector<Tap>& taps) {
  for (const Tap& tap : taps) {
    std::error_code ec;
    fs::create_directories(tap.dir, ec);
    if (ec) throw Error("cannot create tap folder '" + tap.dir.string() + "': " + ec.message());
  }
}

void write_taps(const std::vector<Tap>& taps, std::size_t node, ItemState& item) {
  for (const Tap& tap : taps) {
    if (tap.node != node) continue;
    try {
      write_tap(tap, item);
    } catch (const std::exception& e) {
      item.warnings.push_back("tap " + tap.name + ": " + e.what());
    } catch (...) {
      item.warnings.push_back("tap " + tap.name + ": to_image threw a non-standard exception");
    }
  }
}

}  // namespace vp::engine
