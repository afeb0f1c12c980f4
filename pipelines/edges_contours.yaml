vpipe: 1
name: edges_contours
doc: >
  The first steps of part detection (paper 000, section III-A) on a folder of photos or drawings:
  Canny edges after Gaussian and median smoothing, then the outer contour by ray casting.
  Writes, per image, the contour alone (coloured by orientation) and over the dimmed photo with
  all edges in grey, and one JSON record with the thresholds and pixel counts.

source:
  type: io.ImageFolder
  params: {dir: "${input}"}

stages:
  - id: edges
    type: edges.Canny
    in: {image: source.image}
    params: {sigma: 1.4, median: 3, low: 40, high: 120}   # chosen on the FDCM demo photos (docs/stages.md)
  - id: contour
    type: contour.RayCast
    in: {edges: edges.edges}
    params: {rays: 16}
  - id: contour_image
    type: contour.Draw
    in: {contour: contour.contour}
  - id: overlay
    type: contour.Draw
    in: {contour: contour.contour, edges: edges.edges, image: source.image}

sinks:
  - type: io.JsonLines
    in: {edges: edges.stats, contour: contour.stats}
    params: {path: "${output}/results.jsonl"}
  - type: io.ImageWriter
    in: {image: contour_image.image}
    params: {dir: "${output}/contours", suffix: "_contour"}
  - type: io.ImageWriter
    in: {image: overlay.image}
    params: {dir: "${output}/overlays", suffix: "_overlay"}
