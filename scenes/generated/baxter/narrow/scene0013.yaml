# narrow class, instance 13 for baxter: made by `hyperplan problems generate` (seed 0, attempt 40); see manifest.yaml
name: narrow-baxter-0013
base_offset:
  position: [0.052806, 0.114889, -0.7]
  orientation: [0.0, 0.0, 0.611698, 0.791092]
objects:
  - {name: Can1, cylinder: {radius: 0.03, length: 0.14}, position: [1.1, 0.170422, 0.44], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can2, cylinder: {radius: 0.03, length: 0.14}, position: [0.8, 0.169652, 0.44], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can3, cylinder: {radius: 0.03, length: 0.14}, position: [1.1, -0.285888, 0.69], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can4, cylinder: {radius: 0.03, length: 0.14}, position: [0.8, -0.301629, 0.69], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can5, cylinder: {radius: 0.03, length: 0.14}, position: [1.1, 0.43179, 0.94], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can6, cylinder: {radius: 0.03, length: 0.14}, position: [0.8, 0.431834, 0.94], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can7, cylinder: {radius: 0.03, length: 0.14}, position: [1.1, -0.337635, 1.19], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can8, cylinder: {radius: 0.03, length: 0.14}, position: [0.8, -0.237471, 1.19], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can9, cylinder: {radius: 0.03, length: 0.14}, position: [1.1, 0.291608, 1.44], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can10, cylinder: {radius: 0.03, length: 0.14}, position: [0.8, 0.362333, 1.44], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_bottom, box: [0.62, 1, 0.04], position: [1.0, 0.0, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_middle_bottom, box: [0.62, 1, 0.04], position: [1.0, 0.0, 0.6], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_middle, box: [0.62, 1, 0.04], position: [1.0, 0.0, 0.85], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_middle_top, box: [0.62, 1, 0.04], position: [1.0, 0.0, 1.1], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_top, box: [0.62, 1, 0.04], position: [1.0, 0.0, 1.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_top_top, box: [0.62, 1, 0.04], position: [1.0, 0.0, 1.6], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: shelf_vert, box: [0.62, 0.04, 1.4], position: [1.0, 0.0, 0.9], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: leg_fr, box: [0.04, 0.04, 1.64], position: [0.7, 0.5, 0.82], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: leg_fl, box: [0.04, 0.04, 1.64], position: [0.7, -0.5, 0.82], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: leg_br, box: [0.04, 0.04, 1.64], position: [1.3, 0.5, 0.82], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: leg_bl, box: [0.04, 0.04, 1.64], position: [1.3, -0.5, 0.82], orientation: [0.0, 0.0, 0.0, 1.0]}
