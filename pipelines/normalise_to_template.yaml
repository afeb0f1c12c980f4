vpipe: 1
name: normalise_to_template
doc: >
  The rest of paper 000's Fig. 3 on a folder of part photos: edges, outer contour by ray casting,
  centre and principal orientation, then the contour turned to a template drawing's orientation
  (theta or theta + pi, whichever matches the template better), cropped and scaled to 150 px
  (the coarse stage; set normal.size=400 for the fine one). The template is a line drawing:
  --set template=FILE. Writes per photo the normalised contour and a JSON record with the axis,
  the turn and both chamfer costs.

variables:
  template: {doc: "The template: an image of the part's line drawing", required: true}

source:
  type: io.ImageFolder
  params: {dir: "${input}"}

stages:
  - id: template_image
    type: io.ImageFile
    params: {path: "${template}"}
  - id: template_lines
    type: edges.FromLineArt
    in: {image: template_image.image}
  - id: template_contour
    type: contour.RayCast
    in: {edges: template_lines.edges}
  - id: edges
    type: edges.Canny
    in: {image: source.image}
    params: {sigma: 1.4, median: 3, low: 40, high: 120}
  - id: contour
    type: contour.RayCast
    in: {edges: edges.edges}
  - id: axis
    type: shape.Orientation
    in: {contour: contour.contour}
  - id: normal
    type: shape.Normalize
    in: {contour: contour.contour, template: template_contour.contour}
    params: {size: 150, margin: 4}
  - id: normal_image
    type: contour.Draw
    in: {contour: normal.contour}

sinks:
  - type: io.JsonLines
    in: {axis: axis.axis, transform: normal.transform, contour: normal.contour}
    params: {path: "${output}/results.jsonl"}
  - type: io.ImageWriter
    in: {image: normal_image.image}
    params: {dir: "${output}/normalised", suffix: "_normalised"}
