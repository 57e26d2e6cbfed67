# tall class, instance 16 for baxter: made by `hyperplan problems generate` (seed 0, attempt 35); see manifest.yaml
id: baxter-tall-0016
robot: ../../../../robots/baxter_left.yaml
scene: scene0016.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.683831
  left_s1: 0.587045
  left_e0: 3.042427
  left_e1: 1.090033
  left_w0: -1.995711
  left_w1: 0.832324
  left_w2: -0.867209
description: 'tall: grasp Can3 (start: home; goal: IK of the grasp pose)'
