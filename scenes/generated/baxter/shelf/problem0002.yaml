# shelf class, instance 2 for baxter: made by `hyperplan problems generate` (seed 0, attempt 7); see manifest.yaml
id: baxter-shelf-0002
robot: ../../../../robots/baxter_left.yaml
scene: scene0002.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 1.692701
  left_s1: 0.413831
  left_e0: -2.836151
  left_e1: 1.912812
  left_w0: 2.197774
  left_w1: 1.292661
  left_w2: -0.09205
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
