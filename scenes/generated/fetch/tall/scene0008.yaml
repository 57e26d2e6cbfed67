# tall class, instance 8 for fetch: made by `hyperplan problems generate` (seed 0, attempt 12); see manifest.yaml
name: tall-fetch-0008
base_offset:
  position: [-0.015268, 0.026121, 0.0]
  orientation: [0.0, 0.0, 0.663041, 0.748583]
objects:
  - {name: Can1, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, -0.378346, 1.38], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can2, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, 0.279991, 1.38], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can3, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, -0.133355, 1.38], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can4, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, -0.349473, 0.78], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can5, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, 0.283855, 0.78], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can6, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, 0.388299, 0.78], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can7, cylinder: {radius: 0.03, length: 0.14}, position: [0.9, -0.365978, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can8, cylinder: {radius: 0.03, length: 0.14}, position: [0.7, -0.32598, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can9, cylinder: {radius: 0.03, length: 0.14}, position: [0.5, 0.349643, 1.08], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_bottom, box: [1.2, 1, 0.04], position: [1.0, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_middle_bottom, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.0], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_middle_top, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.3], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_top, box: [1.2, 1, 0.04], position: [1.0, 0.0, 1.6], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_left, box: [1.3, 0.04, 1.64], position: [1.0, -0.5, 0.82], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_right, box: [1.3, 0.04, 1.64], position: [1.0, 0.5, 0.82], orientation: [0.0, 0.0, 0.0, 1.0]}
