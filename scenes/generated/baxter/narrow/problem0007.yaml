# narrow class, instance 7 for baxter: made by `hyperplan problems generate` (seed 0, attempt 12); see manifest.yaml
id: baxter-narrow-0007
robot: ../../../../robots/baxter_left.yaml
scene: scene0007.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 1.231581
  left_s1: -0.677466
  left_e0: 0.529202
  left_e1: 1.760937
  left_w0: 0.821114
  left_w1: -1.513212
  left_w2: -0.675777
description: 'narrow: grasp Can6 (start: home; goal: IK of the grasp pose)'
