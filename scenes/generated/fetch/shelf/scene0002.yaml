# shelf class, instance 2 for fetch: made by `hyperplan problems generate` (seed 0, attempt 2); see manifest.yaml
name: shelf-fetch-0002
base_offset:
  position: [-0.083835, -0.019512, 0.081031]
  orientation: [0.0, 0.0, -0.268375, 0.963314]
objects:
  - {name: Can1, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, -0.110859, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can2, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, 0.15588, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can3, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, -0.228932, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_bottom, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.0], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_left, box: [1.2, 0.04, 0.34], position: [1.0, -0.5, 1.15], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_right, box: [1.2, 0.04, 0.34], position: [1.0, 0.5, 1.15], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_top, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.3], orientation: [0.0, 0.0, 0.0, 1.0]}
