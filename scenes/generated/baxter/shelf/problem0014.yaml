# shelf class, instance 14 for baxter: made by `hyperplan problems generate` (seed 0, attempt 29); see manifest.yaml
id: baxter-shelf-0014
robot: ../../../../robots/baxter_left.yaml
scene: scene0014.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.764798
  left_s1: 0.141692
  left_e0: -1.167329
  left_e1: 1.57208
  left_w0: 0.342234
  left_w1: -1.153881
  left_w2: 1.131958
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
