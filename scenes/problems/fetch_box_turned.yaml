# fetch, box scene; goal: grasp of Can1 (offset [0, 0, 0.25], quat [-0.209, 0.6755, 0.209, 0.6755]),
# found by hyperplan.problems.ik.solve_ik (seed 1); start: home.
id: fetch_box_turned
robot: ../../robots/fetch.yaml
scene: ../box.yaml
start: home
goal:
  torso_lift_joint: 0.265758
  shoulder_pan_joint: 0.141344
  shoulder_lift_joint: -0.243809
  upperarm_roll_joint: 2.334649
  elbow_flex_joint: -0.484296
  forearm_roll_joint: -2.360199
  wrist_flex_joint: 1.47175
  wrist_roll_joint: -0.803448
