# tall class, instance 19 for baxter: made by `hyperplan problems generate` (seed 0, attempt 43); see manifest.yaml
name: tall-baxter-0019
base_offset:
  position: [0.215486, 0.538968, -1.0]
  orientation: [0.0, 0.0, 0.555102, 0.831782]
objects:
  - {name: Can1, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, -0.420661, 1.38], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can2, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, 0.135967, 1.38], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can3, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, -0.290656, 1.38], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can4, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, -0.101477, 0.78], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can5, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, -0.348196, 0.78], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can6, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, -0.16463, 0.78], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can7, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, 0.110535, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can8, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, -0.113873, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can9, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, 0.186902, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_bottom, box: [1.2, 1, 0.04], position: [1.0, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_middle_bottom, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.0], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_middle_top, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.3], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_top, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.6], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_left, box: [1.3, 0.04, 1.64], position: [1.0, -0.5, 0.82], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_right, box: [1.3, 0.04, 1.64], position: [1.0, 0.5, 0.82], orientation: [0.0, 0.0, 0.0, 1.0]}
