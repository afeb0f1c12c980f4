vpipe: 1
name: fdcm_demo
doc: >
  Fast directional chamfer matching (Liu et al., CVPR 2010) with the reference demo's parameters,
  on a folder of edge maps such as the demo's *_edges.pgm (.pgm, .pbm and .png files; any
  non-zero pixel is an edge; for photos use fdcm_photos.yaml). The template is a line-segment
  file or a line drawing, or a folder or manifest of them: --set template=FILE. Writes per image
  the detections under the threshold, best first (box, cost, template, scale, aspect, angle) to
  results.jsonl, and the matched templates drawn over the image to overlays/.

variables:
  template: {doc: "The template: a line-segment file (.txt), a line drawing, a folder of them or a manifest", required: true}

source:
  type: io.ImageFolder
  params: {dir: "${input}", pattern: "*.pgm;*.pbm;*.png", mode: grayscale}   # edge maps, not photos

stages:
  - id: templates
    type: fdcm.Templates
    params: {path: "${template}"}
  - id: edges
    type: edges.FromLineArt
    in: {image: source.image}
    params: {polarity: bright_lines, threshold: 0, thin: false}
  - id: lines
    type: lines.Fit
    in: {edges: edges.edges}
    params: {min_length: 2, max_gap: 2, tolerance: 0.75}   # the reference fits within half-pixel bands; 1 px loses ceazanne
  - id: field
    type: fdcm.Field
    in: {lines: lines.lines}
    params: {channels: 60, truncation: 30, direction_cost: 0.5}
  - id: match
    type: fdcm.Match
    in: {field: field.field, templates: templates.templates}
    # The reference's query scales 1.2^s, s = -7..0, and aspects 1.1^a, a = -1..1.
    params: {template_scale: 0.6761, scale_base: 1.2, scale_from: -7, scale_to: 0,
             aspect_base: 1.1, aspect_from: -1, aspect_to: 1, step: 2, threshold: 0.12}
  - id: overlay
    type: fdcm.Draw
    in: {image: source.image, detections: match.detections, templates: templates.templates}

sinks:
  - type: io.JsonLines
    in: {match: match.detections, stats: match.stats}
    params: {path: "${output}/results.jsonl"}
  - type: io.ImageWriter
    in: {image: overlay.image}
    params: {dir: "${output}/overlays", suffix: "_fdcm"}
