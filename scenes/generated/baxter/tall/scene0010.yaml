# tall class, instance 10 for baxter: made by `hyperplan problems generate` (seed 0, attempt 26); see manifest.yaml
name: tall-baxter-0010
base_offset:
  position: [0.422954, 0.446047, -1.0]
  orientation: [0.0, 0.0, 0.415542, 0.909574]
objects:
  - {name: Can1, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, 0.360419, 1.38], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can2, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, 0.176321, 1.38], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can3, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, -0.133232, 1.38], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can4, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, 0.112321, 0.78], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can5, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, -0.208011, 0.78], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can6, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, 0.285725, 0.78], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can7, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, -0.168512, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can8, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, 0.393856, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can9, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, 0.148004, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_bottom, box: [1.2, 1, 0.04], position: [1.0, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_middle_bottom, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.0], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_middle_top, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.3], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_top, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.6], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_left, box: [1.3, 0.04, 1.64], position: [1.0, -0.5, 0.82], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_right, box: [1.3, 0.04, 1.64], position: [1.0, 0.5, 0.82], orientation: [0.0, 0.0, 0.0, 1.0]}
