# shelf class, instance 8 for fetch: made by `hyperplan problems generate` (seed 0, attempt 12); see manifest.yaml
name: shelf-fetch-0008
base_offset:
  position: [-0.015268, 0.026121, -0.168496]
  orientation: [0.0, 0.0, 0.663041, 0.748583]
objects:
  - {name: Can1, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, -0.378346, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can2, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, 0.279991, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can3, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, -0.133355, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_bottom, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.0], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_left, box: [1.2, 0.04, 0.34], position: [1.0, -0.5, 1.15], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_right, box: [1.2, 0.04, 0.34], position: [1.0, 0.5, 1.15], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_top, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.3], orientation: [0.0, 0.0, 0.0, 1.0]}
