# tall class, instance 11 for baxter: made by `hyperplan problems generate` (seed 0, attempt 26); see manifest.yaml
id: baxter-tall-0011
robot: ../../../../robots/baxter_left.yaml
scene: scene0011.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 0.317723
  left_s1: 0.674026
  left_e0: 0.026574
  left_e1: 0.212708
  left_w0: -2.850103
  left_w1: 0.905204
  left_w2: 2.93879
description: 'tall: grasp Can6 (start: home; goal: IK of the grasp pose)'
