# Written by `hyperplan problems generate`; see README.md.
command: 'hyperplan problems generate --robot baxter --class shelf --count 20 --seed 0 --ik-restarts 30 --max-attempts 500 --valid-in spheres,vamp --output scenes/generated/baxter/shelf'
robot: baxter
robot_file: ../../../../robots/baxter_left.yaml
class: shelf
class_file: ../../../classes/shelf.yaml
seed: 0
count: 20
solvability_check: none
ik_restarts: 30
max_attempts: 500
octomap_check: 0.02
valid_in: [mesh, spheres, vamp]
attempts: 41
rejected:
  start_in_collision: 5
  no_ik: 13
  goal_after_rounding: 0
  octomap_collision: 3
  spheres_collision: 0
  vamp_collision: 0
  not_solvable: 0
instances:
  - {id: baxter-shelf-0001, problem: problem0001.yaml, scene: scene0001.yaml, target: Can3, attempt: 3}
  - {id: baxter-shelf-0002, problem: problem0002.yaml, scene: scene0002.yaml, target: Can3, attempt: 7}
  - {id: baxter-shelf-0003, problem: problem0003.yaml, scene: scene0003.yaml, target: Can3, attempt: 8}
  - {id: baxter-shelf-0004, problem: problem0004.yaml, scene: scene0004.yaml, target: Can3, attempt: 11}
  - {id: baxter-shelf-0005, problem: problem0005.yaml, scene: scene0005.yaml, target: Can3, attempt: 12}
  - {id: baxter-shelf-0006, problem: problem0006.yaml, scene: scene0006.yaml, target: Can3, attempt: 13}
  - {id: baxter-shelf-0007, problem: problem0007.yaml, scene: scene0007.yaml, target: Can3, attempt: 14}
  - {id: baxter-shelf-0008, problem: problem0008.yaml, scene: scene0008.yaml, target: Can3, attempt: 15}
  - {id: baxter-shelf-0009, problem: problem0009.yaml, scene: scene0009.yaml, target: Can3, attempt: 17}
  - {id: baxter-shelf-0010, problem: problem0010.yaml, scene: scene0010.yaml, target: Can3, attempt: 21}
  - {id: baxter-shelf-0011, problem: problem0011.yaml, scene: scene0011.yaml, target: Can3, attempt: 25}
  - {id: baxter-shelf-0012, problem: problem0012.yaml, scene: scene0012.yaml, target: Can3, attempt: 26}
  - {id: baxter-shelf-0013, problem: problem0013.yaml, scene: scene0013.yaml, target: Can3, attempt: 30}
  - {id: baxter-shelf-0014, problem: problem0014.yaml, scene: scene0014.yaml, target: Can3, attempt: 32}
  - {id: baxter-shelf-0015, problem: problem0015.yaml, scene: scene0015.yaml, target: Can3, attempt: 33}
  - {id: baxter-shelf-0016, problem: problem0016.yaml, scene: scene0016.yaml, target: Can3, attempt: 34}
  - {id: baxter-shelf-0017, problem: problem0017.yaml, scene: scene0017.yaml, target: Can3, attempt: 35}
  - {id: baxter-shelf-0018, problem: problem0018.yaml, scene: scene0018.yaml, target: Can3, attempt: 36}
  - {id: baxter-shelf-0019, problem: problem0019.yaml, scene: scene0019.yaml, target: Can3, attempt: 37}
  - {id: baxter-shelf-0020, problem: problem0020.yaml, scene: scene0020.yaml, target: Can3, attempt: 40}
rejections:
  - {attempt: 0, reason: start_in_collision, detail: left_lower_forearm touches shelf_bottom}
  - {attempt: 1, reason: no_ik, detail: 'Can3: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 2, reason: no_ik, detail: 'Can3: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 4, reason: no_ik, detail: 'Can3: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 5, reason: octomap_collision, detail: 'goal at 0.02 m: l_gripper_r_finger_2 touches the octomap'}
  - {attempt: 6, reason: no_ik, detail: 'Can3: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 9, reason: start_in_collision, detail: right_lower_elbow touches shelf_top}
  - {attempt: 10, reason: no_ik, detail: 'Can3: out of reach (triage)'}
  - {attempt: 16, reason: no_ik, detail: 'Can3: out of reach (triage)'}
  - {attempt: 18, reason: no_ik, detail: 'Can3: out of reach (triage)'}
  - {attempt: 19, reason: no_ik, detail: 'Can3: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 20, reason: start_in_collision, detail: left_upper_forearm_visual touches shelf_bottom}
  - {attempt: 22, reason: no_ik, detail: 'Can3: out of reach (triage)'}
  - {attempt: 23, reason: no_ik, detail: 'Can3: out of reach (triage)'}
  - {attempt: 24, reason: start_in_collision, detail: left_upper_forearm touches shelf_bottom}
  - {attempt: 27, reason: no_ik, detail: 'Can3: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 28, reason: no_ik, detail: 'Can3: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 29, reason: octomap_collision, detail: 'start at 0.02 m: right_upper_forearm_visual touches the octomap'}
  - {attempt: 31, reason: no_ik, detail: 'Can3: out of reach (triage)'}
  - {attempt: 38, reason: start_in_collision, detail: left_upper_elbow_visual touches shelf_bottom}
  - {attempt: 39, reason: octomap_collision, detail: 'goal at 0.02 m: l_gripper_r_finger touches the octomap'}
