# tall class, instance 9 for baxter: made by `hyperplan problems generate` (seed 0, attempt 24); see manifest.yaml
id: baxter-tall-0009
robot: ../../../../robots/baxter_left.yaml
scene: scene0009.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.573583
  left_s1: -2.14656
  left_e0: 1.950864
  left_e1: 2.30924
  left_w0: -2.867859
  left_w1: 0.868577
  left_w2: -2.777358
description: 'tall: grasp Can3 (start: home; goal: IK of the grasp pose)'
