# tall class, instance 18 for baxter: made by `hyperplan problems generate` (seed 0, attempt 42); see manifest.yaml
id: baxter-tall-0018
robot: ../../../../robots/baxter_left.yaml
scene: scene0018.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.630545
  left_s1: 0.59312
  left_e0: 1.630664
  left_e1: 1.097093
  left_w0: 1.352452
  left_w1: 0.225111
  left_w2: 2.806991
description: 'tall: grasp Can9 (start: home; goal: IK of the grasp pose)'
