# tall class, instance 1 for baxter: made by `hyperplan problems generate` (seed 0, attempt 0); see manifest.yaml
id: baxter-tall-0001
robot: ../../../../robots/baxter_left.yaml
scene: scene0001.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 1.232895
  left_s1: 0.406695
  left_e0: -0.046593
  left_e1: 0.892607
  left_w0: 0.764242
  left_w1: -1.343399
  left_w2: -0.154877
description: 'tall: grasp Can6 (start: home; goal: IK of the grasp pose)'
