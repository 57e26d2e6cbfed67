# box class, instance 1 for baxter: made by `hyperplan problems generate` (seed 0, attempt 28); see manifest.yaml
id: baxter-box-0001
robot: ../../../../robots/baxter_right.yaml
scene: scene0001.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -0.955228
  right_s1: 0.247674
  right_e0: -0.752027
  right_e1: 0.667768
  right_w0: 1.022893
  right_w1: 0.888053
  right_w2: -0.203181
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
