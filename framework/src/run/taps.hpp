#pragma once
// Debug taps (`vpipe run --tap STAGE.PORT`): what a stage output carries, drawn by its payload
// type's to_image and written as <dir>/<stage>.<port>/<item key>.png for every item the stage
// succeeds on, so that each step of a pipeline can be looked at. A value per view (a stage in a
// map, or a vp.Views<T>) is written as <dir>/<stage>.<port>/<item key>/<view>.png.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>
#include <vp/payload.hpp>

#include "pipeline/plan.hpp"

namespace vp::engine {

struct ItemState;
struct ViewState;

struct Tap {
  std::string name;           // "stage.port", as given to --tap
  std::size_t node = 0;       // index in Plan::nodes
  PortBinding output;         // the output's slot (local to the view when the stage runs in a map)
  bool views = false;         // the slot holds a vp.Views<T>: one drawing per view
  std::filesystem::path dir;  // <tap dir>/<stage>.<port>
};

// Resolves "stage.port" specs against a validated plan. Each problem is an error naming the
// pipeline file: a spec without a dot, an unknown stage (with a suggestion) or output (listing the
// stage's outputs), an output whose type cannot be drawn (listing those that can). A spec given
// twice is tapped once.
std::vector<Tap> resolve_taps(const Plan& plan, const Registry& registry, const std::vector<std::string>& specs,
                              const std::filesystem::path& dir, Diagnostics& diagnostics);

// Creates every tap's folder before the run; throws vp::Error if one cannot be.
void make_tap_folders(const std::vector<Tap>& taps);

// After node `node` has processed `item` (or its `view`, in a map) successfully: draws and writes
// that node's taps. What cannot be drawn or written becomes a warning, and the item still succeeds.
void write_taps(const std::vector<Tap>& taps, std::size_t node, const ItemState& item, ViewState* view,
                std::vector<std::string>& warnings);

}  // namespace vp::engine
