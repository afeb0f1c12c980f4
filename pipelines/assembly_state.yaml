vpipe: 1
name: assembly_state
doc: >
  Which parts of an assembly calibrated views show (paper 001's assembly state, from silhouettes
  instead of its networks): --input a folder of views, --set assembly=FILE the assembly (its parts'
  meshes placed in one frame, and their contacts: docs/multiview.md), --set cameras=FILE the views'
  cameras (Middlebury *_par.txt, BOP scene_camera.json or YAML; views matched by file name). Files
  named <scene>_v<number> are one scene's views (--set group=REGEX for other names). Each view's
  silhouette is the photo above `threshold` on a dark background; the silhouettes are pooled over a
  grid about the assembly, each part scored by the fraction of its own voxels inside all but
  `misses` of the silhouettes that see them, and the state is the valid (connected) one that best
  keeps the parts scoring above `presence`. With --set
  truth=FILE (scene name: [present parts]) each record has the accuracy. Writes results.jsonl
  (present, absent, scores, accuracy, misclassified), drawn/<scene>.png (the assembly graph and
  the state over the first view) and evidence/<scene>.png (the pooled silhouettes' middle slice
  across x, z up).

variables:
  assembly: {doc: "The assembly file: parts, their meshes and poses, contacts or contact_epsilon", required: true}
  cameras: {doc: "The views' camera file (Middlebury *_par.txt, BOP scene_camera.json, or YAML)", required: true}
  truth: {default: "", doc: "A YAML file mapping scene names to the parts present, for the accuracy"}
  group: {default: "(.*)_v[0-9]+", doc: "Regex over file names; files sharing its first capture group are one scene's views"}
  threshold: {default: 20, doc: "Grey level (0..255) above which a pixel is the assembly's"}
  presence: {default: 0.9, doc: "A part is present when this fraction of its voxels are inside all but `misses` of the silhouettes that see them"}
  misses: {default: 1, doc: "The silhouettes a present part's voxel may fall outside of (a bad view's)"}
  resolution: {default: 96, doc: "Voxels along the assembly's longest side"}

source:
  type: io.ImageFolder
  params: {dir: "${input}", group: "${group}"}

stages:
  - id: cameras
    type: io.Cameras
    params: {file: "${cameras}"}
  - id: each_view
    map: source.views
    stages:
      - id: grey
        type: image.Grayscale
        in: {image: each_view.each}
      - id: silhouette
        type: image.Threshold
        in: {image: grey.image}
        params: {threshold: "${threshold}"}
  - id: state
    type: assembly.State
    in: {silhouettes: silhouette.image, cameras: cameras.cameras}
    params:
      assembly: "${assembly}"
      truth: "${truth}"
      presence: "${presence}"
      misses: "${misses}"
      resolution: "${resolution}"
  - id: drawn
    type: assembly.Draw
    in: {views: source.views, cameras: cameras.cameras, state: state.state}
    params: {assembly: "${assembly}"}
  - id: evidence
    type: voxel.Slice
    in: {grid: state.evidence}
    params: {axis: x, at: 0.5}

sinks:
  - type: io.JsonLines
    in: {state: state.state}
    params: {path: "${output}/results.jsonl"}
  - type: io.ImageWriter
    in: {image: drawn.image}
    params: {dir: "${output}/drawn"}
  - type: io.ImageWriter
    in: {image: evidence.image}
    params: {dir: "${output}/evidence"}
