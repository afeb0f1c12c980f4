vpipe: 1
name: visual_hull
doc: >
  The visual hull of an object photographed by calibrated cameras (paper 001's multi-view setting):
  --input a folder of views, --set cameras=FILE their cameras (a Middlebury *_par.txt, a BOP
  scene_camera.json or a YAML file; views are matched to cameras by file name). Files whose names
  differ only in a trailing number are one object's views (dinoSR0001.png, dinoSR0002.png, ...;
  --set group=REGEX for other names). Each view's silhouette is the photo above `threshold` on a dark
  background, dilated by 10 pixels and eroded by 7 (Middlebury's recipe: conservative); the voxels
  inside every silhouette form the hull, on a grid over the object's box found from the cameras
  (--set box="xmin ymin zmin xmax ymax zmax" to give it). Writes per object results.jsonl (bbox_min,
  bbox_max in world units, voxels, each view's reprojection_iou, timings), <object>_surface.ply
  (the hull's surface), <object>_voxels.ply and <object>_voxels.pcd (its voxels' centres, for
  MeshLab and for PCL), <object>_grid.vti (the occupancy grid, for ParaView), <object>_hull.png
  (the hull drawn over the first view), and each view's silhouette to silhouettes/.

variables:
  cameras: {doc: "The views' camera file (Middlebury *_par.txt, BOP scene_camera.json, or YAML)", required: true}
  group: {default: "(.*?)[-_ ]*[0-9]*", doc: "Regex over file names; files sharing its first capture group are one object's views"}
  threshold: {default: 48, doc: "Grey level (0..255) above which a pixel is the object's (Middlebury: 0.19 of full scale)"}
  resolution: {default: 128, doc: "Voxels along the hull's box's longest side"}
  box: {default: "", doc: "The object's box, 'xmin ymin zmin xmax ymax zmax' in world units; empty: found from the cameras"}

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
      - id: mask
        type: image.Threshold
        in: {image: grey.image}
        params: {threshold: "${threshold}"}
      - id: silhouette
        type: image.Morphology
        in: {image: mask.image}
        params: {dilate: 10, erode: 7}
  - id: hull
    type: voxel.VisualHull
    in: {silhouettes: silhouette.image, cameras: cameras.cameras}
    params: {resolution: "${resolution}", box: "${box}"}
  - id: drawn
    type: voxel.DrawHull
    in: {grid: hull.grid, views: source.views, cameras: cameras.cameras}

sinks:
  - type: io.JsonLines
    in: {hull: hull.hull}
    params: {path: "${output}/results.jsonl"}
  - type: voxel.PlyWriter
    in: {grid: hull.grid}
    params: {dir: "${output}"}
  - type: voxel.VtiWriter
    in: {grid: hull.grid}
    params: {dir: "${output}"}
  - type: voxel.PcdWriter
    in: {grid: hull.grid}
    params: {dir: "${output}"}
  - type: io.ImageWriter
    in: {image: drawn.image}
    params: {dir: "${output}", suffix: "_hull"}
  - type: io.ImageWriter
    in: {views: silhouette.image}
    params: {dir: "${output}/silhouettes"}
