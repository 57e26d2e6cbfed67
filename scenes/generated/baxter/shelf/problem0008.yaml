# shelf class, instance 8 for baxter: made by `hyperplan problems generate` (seed 0, attempt 14); see manifest.yaml
id: baxter-shelf-0008
robot: ../../../../robots/baxter_left.yaml
scene: scene0008.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.9492
  left_s1: -0.460721
  left_e0: -1.663187
  left_e1: 0.788202
  left_w0: -0.405487
  left_w1: -1.26937
  left_w2: 1.971058
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
