# table class, instance 8 for fetch: made by `hyperplan problems generate` (seed 0, attempt 19); see manifest.yaml
name: table-fetch-0008
base_offset:
  position: [-0.071417, 0.018502, -0.064634]
  orientation: [0.0, 0.0, -0.61775, 0.786375]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.825793, 0.018162, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.796986, 0.442158, 0.85], orientation: [0.0, 0.0, -0.353326, 0.9355]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.334376, -0.005237, 0.85], orientation: [0.0, 0.0, 0.434665, 0.900592]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.133647, -0.151243, 0.9], orientation: [0.0, 0.0, 0.200769, 0.979639]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.624464, 0.127552, 0.9], orientation: [0.0, 0.0, -0.64214, 0.766588]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.684194, -0.176682, 0.9], orientation: [0.0, 0.0, 0.648427, 0.761276]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [0.981667, 0.231729, 0.9], orientation: [0.0, 0.0, 0.165138, 0.98627]}
