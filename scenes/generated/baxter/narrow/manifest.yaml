# Written by `hyperplan problems generate`; see README.md.
command: 'hyperplan problems generate --robot baxter --class narrow --count 20 --seed 0 --ik-restarts 30 --max-attempts 500 --valid-in spheres,vamp --output scenes/generated/baxter/narrow'
robot: baxter
robot_file: ../../../../robots/baxter_left.yaml
class: narrow
class_file: ../../../classes/narrow.yaml
seed: 0
count: 20
solvability_check: none
ik_restarts: 30
max_attempts: 500
octomap_check: 0.02
valid_in: [mesh, spheres, vamp]
attempts: 70
rejected:
  start_in_collision: 11
  no_ik: 26
  goal_after_rounding: 0
  octomap_collision: 12
  spheres_collision: 0
  vamp_collision: 1
  not_solvable: 0
instances:
  - {id: baxter-narrow-0001, problem: problem0001.yaml, scene: scene0001.yaml, target: Can4, attempt: 3}
  - {id: baxter-narrow-0002, problem: problem0002.yaml, scene: scene0002.yaml, target: Can2, attempt: 5}
  - {id: baxter-narrow-0003, problem: problem0003.yaml, scene: scene0003.yaml, target: Can8, attempt: 7}
  - {id: baxter-narrow-0004, problem: problem0004.yaml, scene: scene0004.yaml, target: Can8, attempt: 8}
  - {id: baxter-narrow-0005, problem: problem0005.yaml, scene: scene0005.yaml, target: Can6, attempt: 14}
  - {id: baxter-narrow-0006, problem: problem0006.yaml, scene: scene0006.yaml, target: Can10, attempt: 17}
  - {id: baxter-narrow-0007, problem: problem0007.yaml, scene: scene0007.yaml, target: Can6, attempt: 26}
  - {id: baxter-narrow-0008, problem: problem0008.yaml, scene: scene0008.yaml, target: Can4, attempt: 27}
  - {id: baxter-narrow-0009, problem: problem0009.yaml, scene: scene0009.yaml, target: Can6, attempt: 30}
  - {id: baxter-narrow-0010, problem: problem0010.yaml, scene: scene0010.yaml, target: Can2, attempt: 32}
  - {id: baxter-narrow-0011, problem: problem0011.yaml, scene: scene0011.yaml, target: Can4, attempt: 33}
  - {id: baxter-narrow-0012, problem: problem0012.yaml, scene: scene0012.yaml, target: Can4, attempt: 37}
  - {id: baxter-narrow-0013, problem: problem0013.yaml, scene: scene0013.yaml, target: Can4, attempt: 40}
  - {id: baxter-narrow-0014, problem: problem0014.yaml, scene: scene0014.yaml, target: Can2, attempt: 48}
  - {id: baxter-narrow-0015, problem: problem0015.yaml, scene: scene0015.yaml, target: Can8, attempt: 50}
  - {id: baxter-narrow-0016, problem: problem0016.yaml, scene: scene0016.yaml, target: Can8, attempt: 57}
  - {id: baxter-narrow-0017, problem: problem0017.yaml, scene: scene0017.yaml, target: Can10, attempt: 58}
  - {id: baxter-narrow-0018, problem: problem0018.yaml, scene: scene0018.yaml, target: Can8, attempt: 60}
  - {id: baxter-narrow-0019, problem: problem0019.yaml, scene: scene0019.yaml, target: Can10, attempt: 67}
  - {id: baxter-narrow-0020, problem: problem0020.yaml, scene: scene0020.yaml, target: Can10, attempt: 69}
rejections:
  - {attempt: 0, reason: start_in_collision, detail: left_lower_forearm touches shelf_middle_bottom}
  - {attempt: 1, reason: no_ik, detail: 'Can10: out of reach (triage)'}
  - {attempt: 2, reason: octomap_collision, detail: 'start at 0.02 m: right_lower_forearm touches the octomap'}
  - {attempt: 4, reason: no_ik, detail: 'Can4: out of reach (triage)'}
  - {attempt: 6, reason: no_ik, detail: 'Can2: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 9, reason: start_in_collision, detail: right_lower_elbow touches shelf_vert}
  - {attempt: 10, reason: no_ik, detail: 'Can8: out of reach (triage)'}
  - {attempt: 11, reason: octomap_collision, detail: 'start at 0.02 m: left_wrist touches the octomap'}
  - {attempt: 12, reason: octomap_collision, detail: 'goal at 0.02 m: left_wrist touches the octomap'}
  - {attempt: 13, reason: no_ik, detail: 'Can2: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 15, reason: no_ik, detail: 'Can10: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 16, reason: no_ik, detail: 'Can8: out of reach (triage)'}
  - {attempt: 18, reason: no_ik, detail: 'Can2: out of reach (triage)'}
  - {attempt: 19, reason: no_ik, detail: 'Can8: out of reach (triage)'}
  - {attempt: 20, reason: start_in_collision, detail: left_lower_forearm touches shelf_middle_bottom}
  - {attempt: 21, reason: octomap_collision, detail: 'goal at 0.02 m: l_gripper_l_finger touches the octomap'}
  - {attempt: 22, reason: no_ik, detail: 'Can4: out of reach (triage)'}
  - {attempt: 23, reason: no_ik, detail: 'Can2: out of reach (triage)'}
  - {attempt: 24, reason: start_in_collision, detail: l_gripper_l_finger touches shelf_bottom}
  - {attempt: 25, reason: start_in_collision, detail: left_lower_forearm touches shelf_middle_bottom}
  - {attempt: 28, reason: octomap_collision, detail: 'goal at 0.02 m: left_gripper_base touches the octomap'}
  - {attempt: 29, reason: no_ik, detail: 'Can6: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 31, reason: start_in_collision, detail: right_upper_forearm_visual touches shelf_vert}
  - {attempt: 34, reason: octomap_collision, detail: 'start at 0.02 m: left_lower_forearm touches the octomap'}
  - {attempt: 35, reason: vamp_collision, detail: 'goal: in collision (VAMP''s spheres)'}
  - {attempt: 36, reason: no_ik, detail: 'Can10: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 38, reason: start_in_collision, detail: l_gripper_l_finger touches shelf_bottom}
  - {attempt: 39, reason: octomap_collision, detail: 'start at 0.02 m: left_wrist touches the octomap'}
  - {attempt: 41, reason: start_in_collision, detail: right_upper_forearm_visual touches shelf_middle}
  - {attempt: 42, reason: no_ik, detail: 'Can2: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 43, reason: octomap_collision, detail: 'goal at 0.02 m: left_gripper_base touches the octomap'}
  - {attempt: 44, reason: no_ik, detail: 'Can2: out of reach (triage)'}
  - {attempt: 45, reason: start_in_collision, detail: l_gripper_l_finger touches shelf_bottom}
  - {attempt: 46, reason: no_ik, detail: 'Can2: out of reach (triage)'}
  - {attempt: 47, reason: octomap_collision, detail: 'goal at 0.02 m: l_gripper_r_finger_2 touches the octomap'}
  - {attempt: 49, reason: no_ik, detail: 'Can8: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 51, reason: octomap_collision, detail: 'start at 0.02 m: right_upper_forearm_visual touches the octomap'}
  - {attempt: 52, reason: no_ik, detail: 'Can4: out of reach (triage)'}
  - {attempt: 53, reason: no_ik, detail: 'Can8: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 54, reason: no_ik, detail: 'Can8: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 55, reason: no_ik, detail: 'Can10: out of reach (triage)'}
  - {attempt: 56, reason: no_ik, detail: 'Can8: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 59, reason: no_ik, detail: 'Can8: out of reach (triage)'}
  - {attempt: 61, reason: octomap_collision, detail: 'goal at 0.02 m: left_gripper_base touches the octomap'}
  - {attempt: 62, reason: no_ik, detail: 'Can6: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 63, reason: no_ik, detail: 'Can10: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 64, reason: start_in_collision, detail: left_lower_forearm touches shelf_middle_bottom}
  - {attempt: 65, reason: no_ik, detail: 'Can2: out of reach (triage)'}
  - {attempt: 66, reason: start_in_collision, detail: right_upper_forearm_visual touches shelf_middle}
  - {attempt: 68, reason: octomap_collision, detail: 'start at 0.02 m: right_lower_forearm touches the octomap'}
