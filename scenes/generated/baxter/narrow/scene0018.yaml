# narrow class, instance 18 for baxter: made by `hyperplan problems generate` (seed 0, attempt 60); see manifest.yaml
name: narrow-baxter-0018
base_offset:
  position: [0.199629, 0.095848, -0.7]
  orientation: [0.0, 0.0, 0.03424, 0.999414]
objects:
  - {name: Can1, cylinder: {radius: 0.03, length: 0.14}, position: [1.1, 0.320613, 0.44], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can2, cylinder: {radius: 0.03, length: 0.14}, position: [0.8, 0.276656, 0.44], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can3, cylinder: {radius: 0.03, length: 0.14}, position: [1.1, -0.205611, 0.69], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can4, cylinder: {radius: 0.03, length: 0.14}, position: [0.8, -0.347986, 0.69], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can5, cylinder: {radius: 0.03, length: 0.14}, position: [1.1, 0.160755, 0.94], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can6, cylinder: {radius: 0.03, length: 0.14}, position: [0.8, 0.094767, 0.94], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can7, cylinder: {radius: 0.03, length: 0.14}, position: [1.1, -0.103339, 1.19], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can8, cylinder: {radius: 0.03, length: 0.14}, position: [0.8, -0.200601, 1.19], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can9, cylinder: {radius: 0.03, length: 0.14}, position: [1.1, 0.201751, 1.44], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can10, cylinder: {radius: 0.03, length: 0.14}, position: [0.8, 0.29654, 1.44], orientation: [0.0, 0.0, 0.0, 1.0]}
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
