# tall class, instance 13 for baxter: made by `hyperplan problems generate` (seed 0, attempt 34); see manifest.yaml
id: baxter-tall-0013
robot: ../../../../robots/baxter_left.yaml
scene: scene0013.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.104284
  left_s1: -0.729941
  left_e0: 1.119398
  left_e1: 1.832053
  left_w0: -1.089263
  left_w1: -0.517742
  left_w2: 0.187046
description: 'tall: grasp Can3 (start: home; goal: IK of the grasp pose)'
