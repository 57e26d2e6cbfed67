# table class, instance 13 for baxter: made by `hyperplan problems generate` (seed 0, attempt 99); see manifest.yaml
name: table-baxter-0013
base_offset:
  position: [0.099091, -0.057528, -0.300511]
  orientation: [0.0, 0.0, 0.094705, 0.995505]
objects:
  - {name: table_top, box: [1.2, 2, 0.04], position: [1.05, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_front, box: [0.05, 0.05, 0.7], position: [0.6, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_front, box: [0.05, 0.05, 0.7], position: [0.6, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_left_back, box: [0.05, 0.05, 0.7], position: [1.5, 0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: table_leg_right_back, box: [0.05, 0.05, 0.7], position: [1.5, -0.85, 0.35], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Can1, cylinder: {radius: 0.03, length: 0.12}, position: [0.889951, -0.014173, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: Cube, box: [0.25, 0.25, 0.25], position: [0.709373, 0.421412, 0.85], orientation: [0.0, 0.0, 0.310984, 0.950415]}
  - {name: Object1, cylinder: {radius: 0.05, length: 0.35}, position: [1.274031, 0.042382, 0.85], orientation: [0.0, 0.0, -0.39456, 0.91887]}
  - {name: Object2, box: [0.2, 0.02, 0.4], position: [0.974398, -0.271268, 0.9], orientation: [0.0, 0.0, 0.063623, 0.997974]}
  - {name: Object3, box: [0.02, 0.2, 0.4], position: [0.664765, 0.205064, 0.9], orientation: [0.0, 0.0, -0.370423, 0.928863]}
  - {name: Object4, box: [0.2, 0.05, 0.35], position: [0.724706, -0.223065, 0.9], orientation: [0.0, 0.0, -0.432776, 0.901501]}
  - {name: Object5, box: [0.2, 0.05, 0.35], position: [1.029684, 0.130916, 0.9], orientation: [0.0, 0.0, -0.192559, 0.981285]}
