# tall class, instance 2 for baxter: made by `hyperplan problems generate` (seed 0, attempt 2); see manifest.yaml
name: tall-baxter-0002
base_offset:
  position: [0.344139, -0.278042, -1.0]
  orientation: [0.0, 0.0, -0.268375, 0.963314]
objects:
  - {name: Can1, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, -0.110859, 1.38], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can2, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, 0.15588, 1.38], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can3, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, -0.228932, 1.38], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can4, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, -0.292392, 0.78], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can5, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, 0.135559, 0.78], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can6, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, -0.201569, 0.78], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can7, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, -0.06062, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can8, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, -0.062099, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can9, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, 0.005237, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_bottom, box: [1.2, 1, 0.04], position: [1.0, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_middle_bottom, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.0], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_middle_top, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.3], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_top, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.6], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_left, box: [1.3, 0.04, 1.64], position: [1.0, -0.5, 0.82], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_right, box: [1.3, 0.04, 1.64], position: [1.0, 0.5, 0.82], orientation: [0.0, 0.0, 0.0, 1.0]}
