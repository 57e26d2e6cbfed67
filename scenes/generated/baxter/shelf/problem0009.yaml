# shelf class, instance 9 for baxter: made by `hyperplan problems generate` (seed 0, attempt 15); see manifest.yaml
id: baxter-shelf-0009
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
  left_s0: 1.256546
  left_s1: -1.047748
  left_e0: -1.851524
  left_e1: 1.956842
  left_w0: -1.040625
  left_w1: -1.479606
  left_w2: 1.37066
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
