vpipe: 1
name: detect_parts_direct
doc: >
  detect_parts.yaml without the candidate selection, as paper 000's Table I: the quadrant-corner
  homography and the fine chamfer match of all edges against every drawing, cost = cost2 (no
  coarse stage, so cost1 is null). Same input, templates and outputs as detect_parts.yaml; it
  exists to be compared with it (accuracy and time per query set).

variables:
  templates: {doc: "A folder of manual drawings, one per part (dark lines on light)", required: true}
  group: {default: "(.*)/[^/]*", doc: "Regex over file paths (without extension); files sharing its first capture group are one query set"}
  mode: {default: direct, doc: "direct (the fine stage against every drawing, Table I) or candidates (Table II)"}
  candidates: {default: 3, doc: "k: drawings the coarse stage passes to the fine one"}

source:
  type: io.ImageFolder
  params: {dir: "${input}", recursive: true, group: "${group}"}

stages:
  - id: templates
    type: detect.Templates
    params: {dir: "${templates}"}
  - id: each_view
    map: source.views
    stages:
      - id: edges
        type: edges.Canny
        in: {image: each_view.each}
        params: {sigma: 1.0, median: 3, low: 30, high: 90, colour: true}
      - id: contour
        type: contour.RayCast
        in: {edges: edges.edges}
  - id: detect
    type: detect.Parts
    in: {edges: edges.edges, contours: contour.contour, images: source.views, templates: templates.templates}
    params: {mode: "${mode}", candidates: "${candidates}", alpha: 0.6, beta: 0.4, fusion: best_view}
  - id: overlay
    type: detect.Draw
    in: {views: source.views, detection: detect.detection, templates: templates.templates}

sinks:
  - type: io.JsonLines
    in: {detection: detect.detection}
    params: {path: "${output}/results.jsonl"}
  - type: io.ImageWriter
    in: {image: overlay.image}
    params: {dir: "${output}/overlays", suffix: "_detected"}
