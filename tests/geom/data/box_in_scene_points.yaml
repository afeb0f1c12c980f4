# Points of opencv/box.png and where they lie in opencv/box_in_scene.png, labelled by looking at
# 10x crops of both images with a pixel grid (coordinates of pixel centres, as OpenCV's warps use:
# a pixel's outer edge is at .5). Only what is visible is labelled: the box's right corners are
# behind the rice box and its bottom-left corner is under the bag, so the points are the box's
# top-left corner, its printed frame's top-left corner and three corners of its photo window
# (the fourth is behind the rice box too). Each is an outer corner of a dark line or area.
points:
  - {name: box top-left corner, reference: [-0.5, -0.5], scene: [118.5, 160.6]}
  - {name: printed frame top-left corner, reference: [21.5, 10.5], scene: [126.7, 165.7]}
  - {name: photo window top-left corner, reference: [140.0, 18.3], scene: [184.7, 176.5]}
  - {name: photo window bottom-left corner, reference: [138.5, 202.5], scene: [165.2, 271.7]}
  - {name: photo window bottom-right corner, reference: [279.5, 203.5], scene: [243.5, 282.7]}
