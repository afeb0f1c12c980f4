vpipe: 1
name: detect_parts
doc: >
  Which part of an assembly manual each query set of photos shows (paper 000, section III-B and
  Table II): edges and the outer contour of every view; a coarse chamfer match of the outlines
  against every drawing picks the k best candidates; the quadrant-corner homography warps each
  view onto each candidate and a fine chamfer match of all edges gives cost2; cost = 0.6·cost1 +
  0.4·cost2, fused over the views (the best view). --input is a folder of query sets, one
  subfolder of photos each (<set>/<view>.png, as render_query_sets.yaml writes; --set group=REGEX
  for other layouts); --set templates=DIR a folder of drawings, one per part, the file's stem
  naming the part. Writes per set the decision (part, or unknown), cost1, cost2, cost, robustness,
  IoU, the candidates and the deciding view to results.jsonl, and the matched drawing over the
  deciding view to overlays/.

variables:
  templates: {doc: "A folder of manual drawings, one per part (dark lines on light)", required: true}
  group: {default: "(.*)/[^/]*", doc: "Regex over file paths (without extension); files sharing its first capture group are one query set"}
  mode: {default: candidates, doc: "candidates (coarse then fine, Table II) or direct (fine against every drawing, Table I)"}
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
