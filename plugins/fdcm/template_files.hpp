#pragma once
// Reading template sets: a single file, a folder of them, or a manifest listing them with their
// metadata. A template file is either
//   - a line-segment file (.txt, the FDCM demo's format): "width height", the segment count,
//     then "x1 y1 x2 y2" per segment; or
//   - an image of a line drawing or an edge map (.png .pgm .jpg ...), whose lines are thinned
//     and fitted with lines.Fit's fitter.
// Metadata (name, part, theta, phi, psi; angles in degrees) comes from a manifest
// (.yaml/.yml/.json: {templates: [{file: ..., name: ..., part: ..., theta: ..., ...}]}, files
// relative to it) or from a sidecar beside a template file (<stem>.yaml or <stem>.json).
// Every error names the file, and the line where there is one.
#include <filesystem>
#include <vp/vision/template_set.hpp>

#include "fit_lines.hpp"

namespace vp::fdcm {

struct TemplateLoadSettings {
  lines::FitSettings fit;   // for image templates
  int ink_threshold = 128;  // image templates: a pixel darker than this (on a light page) is ink
};

// Whether a file is an image a template (or a drawing) can be read from, by its extension.
bool is_image_file(const std::filesystem::path& file);

TemplateSet load_templates(const std::filesystem::path& path, const TemplateLoadSettings& settings);

// One line-segment file. Throws vp::Error naming the file and line.
LineSet read_segment_file(const std::filesystem::path& file);

// The text of a line-segment file holding `lines` (the demo's format, which read_segment_file
// reads back to the same segments within 0.005 px). Throws vp::Error for an empty image size.
std::string segment_file_text(const LineSet& lines);

// One image template: its drawing's lines, fitted. Ink strokes are thinned to their centre lines;
// a filled region (ink wider than kFilledRadius * 2 pixels somewhere, a silhouette) is outlined
// instead, since its skeleton is no line the drawing has, and `warnings` (if given) says so.
LineSet read_image_template(const std::filesystem::path& file, const TemplateLoadSettings& settings,
                            std::vector<std::string>* warnings = nullptr);
inline constexpr double kFilledRadius = 6.0;  // a stroke 8 px wide reaches 4·√2 at a square corner

}  // namespace vp::fdcm
