# box class, instance 1 for baxter: made by `hyperplan problems generate` (seed 0, attempt 68); see manifest.yaml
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
  right_s0: -1.316648
  right_s1: 0.1998
  right_e0: -0.083847
  right_e1: 0.251373
  right_w0: 0.091294
  right_w1: 1.120575
  right_w2: -0.102211
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
