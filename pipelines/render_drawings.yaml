vpipe: 1
name: render_drawings
doc: >
  Manual-style line drawings of meshes: every .obj, .ply and .stl of --input is drawn as an
  assembly manual draws a part (silhouette, creases and depth steps, black on white) from one
  viewpoint, into <output>/<mesh>.png — the templates the detection pipelines match against.
  Renders with VTK through an X server: run under `xvfb-run -a`.

variables:
  viewpoint: {default: "35,30", doc: "θ,φ(,ψ) in degrees: azimuth about the mesh's z axis, elevation, roll"}
  up: {default: z, doc: "The meshes' up axis: z (CAD) or y (ShapeNet, most OBJ exports)"}
  size: {default: 400, doc: "Width and height of the drawings, pixels"}

source:
  type: render.MeshFolder
  params: {dir: "${input}"}

stages:
  - id: drawing
    type: render.Views
    in: {mesh: source.mesh}
    params: {style: drawing, viewpoints: "${viewpoint}", up: "${up}", width: "${size}", height: "${size}", line_width: 2}

sinks:
  - type: io.ImageWriter
    in: {image: drawing.image}
    params: {dir: "${output}"}
  - type: io.JsonLines
    in: {mesh: source.mesh}
    params: {path: "${output}/drawings.jsonl"}
