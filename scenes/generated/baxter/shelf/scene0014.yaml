# shelf class, instance 14 for baxter: made by `hyperplan problems generate` (seed 0, attempt 32); see manifest.yaml
name: shelf-baxter-0014
base_offset:
  position: [0.325365, 0.129665, -0.320974]
  orientation: [0.0, 0.0, 0.049299, 0.998784]
objects:
  - {name: Can1, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, -0.436897, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can2, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, -0.111894, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can3, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, -0.083884, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_bottom, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.0], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_left, box: [1.2, 0.04, 0.34], position: [1.0, -0.5, 1.15], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_right, box: [1.2, 0.04, 0.34], position: [1.0, 0.5, 1.15], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_top, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.3], orientation: [0.0, 0.0, 0.0, 1.0]}
