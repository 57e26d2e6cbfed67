# shelf class, instance 6 for baxter: made by `hyperplan problems generate` (seed 0, attempt 13); see manifest.yaml
id: baxter-shelf-0006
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
  left_s0: -0.503732
  left_s1: -0.131755
  left_e0: -1.389784
  left_e1: 1.509918
  left_w0: -0.008305
  left_w1: -0.904093
  left_w2: 1.352566
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
