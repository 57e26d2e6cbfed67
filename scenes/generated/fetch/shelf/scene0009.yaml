# shelf class, instance 9 for fetch: made by `hyperplan problems generate` (seed 0, attempt 15); see manifest.yaml
name: shelf-fetch-0009
base_offset:
  position: [0.024404, -0.041801, 0.220941]
  orientation: [0.0, 0.0, 0.687787, 0.725913]
objects:
  - {name: Can1, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, 0.025088, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can2, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, 0.283001, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can3, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, -0.329369, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_bottom, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.0], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_left, box: [1.2, 0.04, 0.34], position: [1.0, -0.5, 1.15], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_right, box: [1.2, 0.04, 0.34], position: [1.0, 0.5, 1.15], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_top, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.3], orientation: [0.0, 0.0, 0.0, 1.0]}
