#include "run/taps.hpp"

#include <algorithm>
#include <vp/files.hpp>
#include <vp/image_files.hpp>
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

void write_drawing(const Payload& value, const fs::path& file) {
  cv::Mat image;
  value.info()->draw(value.raw(), image);
  if (image.empty()) throw Error("nothing was drawn");
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    throw Error("to_image drew " + std::to_string(image.channels()) + " channel(s) of " + depth_name(image.depth()) +
                "; it must draw 8U with 1 or 3 channels");
  }
  std::vector<uchar> bytes;
  encode_image(image, ".png", bytes);
  write_file_atomically(file, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

void write_tap(const Tap& tap, const ItemState& item, const ViewState* view) {
  // Keys of recursive folder sources hold '/': they become subfolders, but never leave the folder.
  if (tap.output.local) {
    const Payload& value = view->values[static_cast<std::size_t>(tap.output.slot)];
    write_drawing(value, path_inside(tap.dir, fs::path(item.spec.key) / (view->view->name + ".png")));
    return;
  }
  const Payload& value = item.values[static_cast<std::size_t>(tap.output.slot)];
  if (!tap.views) {
    write_drawing(value, path_inside(tap.dir, item.spec.key + ".png"));
    return;
  }
  const ViewsBase& set = value.info()->as_views(value.raw());
  for (std::size_t i = 0; i < set.size(); ++i) {
    write_drawing(set.payload(i), path_inside(tap.dir, fs::path(item.spec.key) / (set.view(i).name + ".png")));
  }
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
    const std::string& type =
        out->local ? plan.maps[static_cast<std::size_t>(node->map)].local_types[static_cast<std::size_t>(out->slot)]
                   : plan.slot_types[static_cast<std::size_t>(out->slot)];
    const TypeEntry* entry = registry.find_payload_type(type);
    const TypeInfo* drawn = entry == nullptr                  ? nullptr
                            : entry->info->element != nullptr ? entry->info->element
                                                              : entry->info;
    if (drawn == nullptr || drawn->draw == nullptr) {
      error(node->label(), "output '" + port + "' carries " + type +
                               ", which cannot be drawn (drawable types: " + join(registry.drawable_types()) + ")");
      continue;
    }
    if (std::any_of(taps.begin(), taps.end(), [&](const Tap& t) { return t.name == spec; })) continue;
    taps.push_back(
        {spec, static_cast<std::size_t>(node - plan.nodes.begin()), *out, entry->info->element != nullptr, dir / spec});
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

void write_taps(const std::vector<Tap>& taps, std::size_t node, const ItemState& item, ViewState* view,
                std::vector<std::string>& warnings) {
  for (const Tap& tap : taps) {
    if (tap.node != node) continue;
    try {
      write_tap(tap, item, view);
    } catch (const std::exception& e) {
      warnings.push_back("tap " + tap.name + ": " + e.what());
    } catch (...) {
      warnings.push_back("tap " + tap.name + ": to_image threw a non-standard exception");
    }
  }
}

}  // namespace vp::engine
