# Written by `hyperplan problems generate`; see README.md.
command: 'hyperplan problems generate --robot fetch --class table --count 20 --seed 0 --ik-restarts 30 --max-attempts 500 --valid-in spheres,vamp --output scenes/generated/fetch/table'
robot: fetch
robot_file: ../../../../robots/fetch.yaml
class: table
class_file: ../../../classes/table.yaml
seed: 0
count: 20
solvability_check: none
ik_restarts: 30
max_attempts: 500
octomap_check: 0.02
valid_in: [mesh, spheres, vamp]
attempts: 38
rejected:
  start_in_collision: 0
  no_ik: 15
  goal_after_rounding: 0
  octomap_collision: 3
  spheres_collision: 0
  vamp_collision: 0
  not_solvable: 0
instances:
  - {id: fetch-table-0001, problem: problem0001.yaml, scene: scene0001.yaml, target: Can1, attempt: 4}
  - {id: fetch-table-0002, problem: problem0002.yaml, scene: scene0002.yaml, target: Can1, attempt: 8}
  - {id: fetch-table-0003, problem: problem0003.yaml, scene: scene0003.yaml, target: Can1, attempt: 10}
  - {id: fetch-table-0004, problem: problem0004.yaml, scene: scene0004.yaml, target: Can1, attempt: 11}
  - {id: fetch-table-0005, problem: problem0005.yaml, scene: scene0005.yaml, target: Can1, attempt: 12}
  - {id: fetch-table-0006, problem: problem0006.yaml, scene: scene0006.yaml, target: Can1, attempt: 13}
  - {id: fetch-table-0007, problem: problem0007.yaml, scene: scene0007.yaml, target: Can1, attempt: 18}
  - {id: fetch-table-0008, problem: problem0008.yaml, scene: scene0008.yaml, target: Can1, attempt: 19}
  - {id: fetch-table-0009, problem: problem0009.yaml, scene: scene0009.yaml, target: Can1, attempt: 20}
  - {id: fetch-table-0010, problem: problem0010.yaml, scene: scene0010.yaml, target: Can1, attempt: 22}
  - {id: fetch-table-0011, problem: problem0011.yaml, scene: scene0011.yaml, target: Can1, attempt: 24}
  - {id: fetch-table-0012, problem: problem0012.yaml, scene: scene0012.yaml, target: Can1, attempt: 26}
  - {id: fetch-table-0013, problem: problem0013.yaml, scene: scene0013.yaml, target: Can1, attempt: 28}
  - {id: fetch-table-0014, problem: problem0014.yaml, scene: scene0014.yaml, target: Can1, attempt: 29}
  - {id: fetch-table-0015, problem: problem0015.yaml, scene: scene0015.yaml, target: Can1, attempt: 30}
  - {id: fetch-table-0016, problem: problem0016.yaml, scene: scene0016.yaml, target: Can1, attempt: 32}
  - {id: fetch-table-0017, problem: problem0017.yaml, scene: scene0017.yaml, target: Can1, attempt: 33}
  - {id: fetch-table-0018, problem: problem0018.yaml, scene: scene0018.yaml, target: Can1, attempt: 34}
  - {id: fetch-table-0019, problem: problem0019.yaml, scene: scene0019.yaml, target: Can1, attempt: 36}
  - {id: fetch-table-0020, problem: problem0020.yaml, scene: scene0020.yaml, target: Can1, attempt: 37}
rejections:
  - {attempt: 0, reason: octomap_collision, detail: 'goal at 0.02 m: r_gripper_finger_link touches the octomap'}
  - {attempt: 1, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 2, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 3, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 5, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 6, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 7, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 9, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 14, reason: octomap_collision, detail: 'goal at 0.02 m: gripper_link touches the octomap'}
  - {attempt: 15, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 16, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 17, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 21, reason: octomap_collision, detail: 'goal at 0.02 m: l_gripper_finger_link touches the octomap'}
  - {attempt: 23, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 25, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 27, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 31, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 35, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
