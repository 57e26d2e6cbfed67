# tall class, instance 6 for baxter: made by `hyperplan problems generate` (seed 0, attempt 14); see manifest.yaml
id: baxter-tall-0006
robot: ../../../../robots/baxter_left.yaml
scene: scene0006.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.356096
  left_s1: 0.607044
  left_e0: -0.36681
  left_e1: 0.372642
  left_w0: 0.511388
  left_w1: -0.944942
  left_w2: 0.009056
description: 'tall: grasp Can6 (start: home; goal: IK of the grasp pose)'
