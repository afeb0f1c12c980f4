vpipe: 1
name: render_query_sets
doc: >
  Photo-like query sets of meshes, as paper 000 shoots its parts: every mesh of --input is
  photographed --set copies=N times, each time from four cameras (three sides and the top), with
  its own colour, light, cluttered background, noise and small pose changes (seeded by --set
  seed and the set's name, so runs repeat). Writes <output>/<mesh>_<k>/view<i>.png, the layout
  the detection pipelines read. Renders with VTK through an X server: run under `xvfb-run -a`.

variables:
  copies: {default: 3, doc: "Query sets per mesh"}
  viewpoints: {default: "35,30; 155,30; 275,30; 0,90", doc: "The cameras: θ,φ(,ψ) in degrees, separated by ';'"}
  jitter: {default: 6, doc: "Random change of each camera's angles, up to this many degrees"}
  seed: {default: 1, doc: "Seeds colours, lights, backgrounds and the jitter"}
  up: {default: z, doc: "The meshes' up axis: z (CAD) or y (ShapeNet, most OBJ exports)"}
  size: {default: 400, doc: "Width and height of the photos, pixels"}

source:
  type: render.MeshFolder
  params: {dir: "${input}", copies: "${copies}"}

stages:
  - id: photos
    type: render.Views
    in: {mesh: source.mesh}
    params: {style: photo, viewpoints: "${viewpoints}", jitter: "${jitter}", seed: "${seed}",
             up: "${up}", width: "${size}", height: "${size}", noise: 3}

sinks:
  - type: io.ImageWriter
    in: {views: photos.views}
    params: {dir: "${output}"}
