# table class, instance 11 for baxter: made by `hyperplan problems generate` (seed 0, attempt 139); see manifest.yaml
name: table-baxter-0011
base_offset:
  position: [0.153626, -0.012975, -0.42606]
  orientation: [0.0, 0.0, -0.088402, 0.996085]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.830889, 0.007716, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.657747, 0.368417, 0.85], orientation: [0.0, 0.0, -0.122687, 0.992445]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.406434, 0.045682, 0.85], orientation: [0.0, 0.0, 0.149731, 0.988727]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [1.100077, -0.104948, 0.9], orientation: [0.0, 0.0, -0.035505, 0.99937]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.567878, 0.275549, 0.9], orientation: [0.0, 0.0, -0.582079, 0.813132]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.589326, -0.174023, 0.9], orientation: [0.0, 0.0, 0.447711, 0.894179]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.078745, 0.245041, 0.9], orientation: [0.0, 0.0, -0.012575, 0.999921]}
