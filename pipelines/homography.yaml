vpipe: 1
name: homography
doc: >
  Where a reference image (a box, a poster, a page) lies in each query image of a folder: local
  features (AKAZE by default) matched with the ratio test, a robust homography (MAGSAC), refined
  on its inliers. Writes per image the homography H (9 numbers, row-major, reference pixels onto
  query pixels), its matches, inliers and method to results.jsonl, and the reference's outline
  drawn on the query to overlays/. An image where too few features agree fails with the counts.

variables:
  reference: {doc: "The reference image: the planar object or scene to find", required: true}

source:
  type: io.ImageFolder
  params: {dir: "${input}", mode: grayscale}

stages:
  - id: reference
    type: io.ImageFile
    params: {path: "${reference}", mode: grayscale}
  - id: homography
    type: geom.FeatureHomography
    in: {reference: reference.image, image: source.image}
    params: {features: akaze, estimator: magsac, ratio: 0.8, reprojection: 3.0, min_inliers: 12}
  - id: overlay
    type: geom.DrawHomography
    in: {image: source.image, homography: homography.homography}

sinks:
  - type: io.JsonLines
    in: {homography: homography.homography}
    params: {path: "${output}/results.jsonl"}
  - type: io.ImageWriter
    in: {image: overlay.image}
    params: {dir: "${output}/overlays", suffix: "_homography"}
