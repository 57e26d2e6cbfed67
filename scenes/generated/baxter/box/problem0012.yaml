# box class, instance 12 for baxter: made by `hyperplan problems generate` (seed 0, attempt 369); see manifest.yaml
id: baxter-box-0012
robot: ../../../../robots/baxter_right.yaml
scene: scene0012.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -0.840549
  right_s1: 0.041833
  right_e0: -1.000021
  right_e1: 0.922563
  right_w0: 1.235893
  right_w1: 1.097792
  right_w2: -0.499116
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
