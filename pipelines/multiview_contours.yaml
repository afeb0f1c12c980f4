vpipe: 1
name: multiview_contours
doc: >
  Edges and outer contours of every view of multi-view items (paper 001's input: several photos of
  one object): files whose names share what comes before `_cam<N>` form one item (--set
  group=REGEX for other names), and the edge and contour stages run once per view, the views side
  by side. Writes per item one JSON record with every view's thresholds and pixel counts, and per
  view the contour over the dimmed photo in overlays/<item>/<view>.png.

variables:
  group: {default: "(.*)_cam[0-9]+", doc: "Regex over file names; files sharing its first capture group are one item"}

source:
  type: io.ImageFolder
  params: {dir: "${input}", group: "${group}"}

stages:
  - id: each_view
    map: source.views                      # the stages below run once per view of the item
    stages:
      - id: edges
        type: edges.Canny
        in: {image: each_view.each}
        params: {sigma: 1.4, median: 3, low: 40, high: 120}
      - id: contour
        type: contour.RayCast
        in: {edges: edges.edges}
      - id: overlay
        type: contour.Draw
        in: {contour: contour.contour, edges: edges.edges, image: each_view.each}

sinks:
  - type: io.JsonLines
    in: {edges: edges.stats, contour: contour.stats}   # outside the map: one value per view
    params: {path: "${output}/results.jsonl"}
  - type: io.ImageWriter
    in: {views: overlay.image}
    params: {dir: "${output}/overlays"}
