# shelf class, instance 18 for fetch: made by `hyperplan problems generate` (seed 0, attempt 52); see manifest.yaml
name: shelf-fetch-0018
base_offset:
  position: [0.022491, -0.060151, -0.123758]
  orientation: [0.0, 0.0, -0.527909, 0.849301]
objects:
  - {name: Can1, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, 0.26389, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can2, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, -0.420364, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can3, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, 0.047368, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_bottom, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.0], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_left, box: [1.2, 0.04, 0.34], position: [1.0, -0.5, 1.15], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_right, box: [1.2, 0.04, 0.34], position: [1.0, 0.5, 1.15], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_top, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.3], orientation: [0.0, 0.0, 0.0, 1.0]}
