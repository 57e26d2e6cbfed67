# Written by `hyperplan problems generate`; see README.md.
command: 'hyperplan problems generate --robot fetch --class shelf --count 20 --seed 0 --ik-restarts 30 --max-attempts 500 --valid-in spheres,vamp --output scenes/generated/fetch/shelf'
robot: fetch
robot_file: ../../../../robots/fetch.yaml
class: shelf
class_file: ../../../classes/shelf.yaml
seed: 0
count: 20
solvability_check: none
ik_restarts: 30
max_attempts: 500
octomap_check: 0.02
valid_in: [mesh, spheres, vamp]
attempts: 64
rejected:
  start_in_collision: 0
  no_ik: 23
  goal_after_rounding: 0
  octomap_collision: 21
  spheres_collision: 0
  vamp_collision: 0
  not_solvable: 0
instances:
  - {id: fetch-shelf-0001, problem: problem0001.yaml, scene: scene0001.yaml, target: Can1, attempt: 0}
  - {id: fetch-shelf-0002, problem: problem0002.yaml, scene: scene0002.yaml, target: Can1, attempt: 2}
  - {id: fetch-shelf-0003, problem: problem0003.yaml, scene: scene0003.yaml, target: Can1, attempt: 3}
  - {id: fetch-shelf-0004, problem: problem0004.yaml, scene: scene0004.yaml, target: Can1, attempt: 4}
  - {id: fetch-shelf-0005, problem: problem0005.yaml, scene: scene0005.yaml, target: Can1, attempt: 5}
  - {id: fetch-shelf-0006, problem: problem0006.yaml, scene: scene0006.yaml, target: Can1, attempt: 7}
  - {id: fetch-shelf-0007, problem: problem0007.yaml, scene: scene0007.yaml, target: Can1, attempt: 8}
  - {id: fetch-shelf-0008, problem: problem0008.yaml, scene: scene0008.yaml, target: Can1, attempt: 12}
  - {id: fetch-shelf-0009, problem: problem0009.yaml, scene: scene0009.yaml, target: Can1, attempt: 15}
  - {id: fetch-shelf-0010, problem: problem0010.yaml, scene: scene0010.yaml, target: Can1, attempt: 16}
  - {id: fetch-shelf-0011, problem: problem0011.yaml, scene: scene0011.yaml, target: Can1, attempt: 17}
  - {id: fetch-shelf-0012, problem: problem0012.yaml, scene: scene0012.yaml, target: Can1, attempt: 25}
  - {id: fetch-shelf-0013, problem: problem0013.yaml, scene: scene0013.yaml, target: Can1, attempt: 26}
  - {id: fetch-shelf-0014, problem: problem0014.yaml, scene: scene0014.yaml, target: Can1, attempt: 33}
  - {id: fetch-shelf-0015, problem: problem0015.yaml, scene: scene0015.yaml, target: Can1, attempt: 36}
  - {id: fetch-shelf-0016, problem: problem0016.yaml, scene: scene0016.yaml, target: Can1, attempt: 37}
  - {id: fetch-shelf-0017, problem: problem0017.yaml, scene: scene0017.yaml, target: Can1, attempt: 39}
  - {id: fetch-shelf-0018, problem: problem0018.yaml, scene: scene0018.yaml, target: Can1, attempt: 52}
  - {id: fetch-shelf-0019, problem: problem0019.yaml, scene: scene0019.yaml, target: Can1, attempt: 58}
  - {id: fetch-shelf-0020, problem: problem0020.yaml, scene: scene0020.yaml, target: Can1, attempt: 63}
rejections:
  - {attempt: 1, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 6, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 9, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 10, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 11, reason: octomap_collision, detail: 'goal at 0.02 m: forearm_roll_link touches the octomap'}
  - {attempt: 13, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 14, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 18, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 19, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 20, reason: octomap_collision, detail: 'goal at 0.02 m: upperarm_roll_link touches the octomap'}
  - {attempt: 21, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 22, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 23, reason: octomap_collision, detail: 'goal at 0.02 m: r_gripper_finger_link touches the octomap'}
  - {attempt: 24, reason: octomap_collision, detail: 'goal at 0.02 m: wrist_flex_link touches the octomap'}
  - {attempt: 27, reason: octomap_collision, detail: 'goal at 0.02 m: wrist_flex_link touches the octomap'}
  - {attempt: 28, reason: octomap_collision, detail: 'goal at 0.02 m: r_gripper_finger_link touches the octomap'}
  - {attempt: 29, reason: octomap_collision, detail: 'goal at 0.02 m: wrist_flex_link touches the octomap'}
  - {attempt: 30, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 31, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 32, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 34, reason: octomap_collision, detail: 'goal at 0.02 m: forearm_roll_link touches the octomap'}
  - {attempt: 35, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 38, reason: octomap_collision, detail: 'goal at 0.02 m: forearm_roll_link touches the octomap'}
  - {attempt: 40, reason: octomap_collision, detail: 'goal at 0.02 m: wrist_flex_link touches the octomap'}
  - {attempt: 41, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 42, reason: octomap_collision, detail: 'goal at 0.02 m: gripper_link touches the octomap'}
  - {attempt: 43, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 44, reason: octomap_collision, detail: 'goal at 0.02 m: wrist_flex_link touches the octomap'}
  - {attempt: 45, reason: octomap_collision, detail: 'goal at 0.02 m: gripper_link touches the octomap'}
  - {attempt: 46, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 47, reason: octomap_collision, detail: 'goal at 0.02 m: elbow_flex_link touches the octomap'}
  - {attempt: 48, reason: octomap_collision, detail: 'goal at 0.02 m: wrist_flex_link touches the octomap'}
  - {attempt: 49, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 50, reason: octomap_collision, detail: 'goal at 0.02 m: wrist_flex_link touches the octomap'}
  - {attempt: 51, reason: octomap_collision, detail: 'goal at 0.02 m: forearm_roll_link touches the octomap'}
  - {attempt: 53, reason: octomap_collision, detail: 'goal at 0.02 m: wrist_flex_link touches the octomap'}
  - {attempt: 54, reason: octomap_collision, detail: 'goal at 0.02 m: forearm_roll_link touches the octomap'}
  - {attempt: 55, reason: octomap_collision, detail: 'goal at 0.02 m: elbow_flex_link touches the octomap'}
  - {attempt: 56, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 57, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 59, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 60, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 61, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 62, reason: octomap_collision, detail: 'goal at 0.02 m: wrist_flex_link touches the octomap'}
