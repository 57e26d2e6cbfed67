# Written by `hyperplan problems generate`; see README.md.
command: 'hyperplan problems generate --robot fetch --class box --count 20 --seed 0 --ik-restarts 30 --max-attempts 500 --valid-in spheres,vamp --output scenes/generated/fetch/box'
robot: fetch
robot_file: ../../../../robots/fetch.yaml
class: box
class_file: ../../../classes/box.yaml
seed: 0
count: 20
solvability_check: none
ik_restarts: 30
max_attempts: 500
octomap_check: 0.02
valid_in: [mesh, spheres, vamp]
attempts: 42
rejected:
  start_in_collision: 0
  no_ik: 20
  goal_after_rounding: 0
  octomap_collision: 2
  spheres_collision: 0
  vamp_collision: 0
  not_solvable: 0
instances:
  - {id: fetch-box-0001, problem: problem0001.yaml, scene: scene0001.yaml, target: Can1, attempt: 0}
  - {id: fetch-box-0002, problem: problem0002.yaml, scene: scene0002.yaml, target: Can1, attempt: 2}
  - {id: fetch-box-0003, problem: problem0003.yaml, scene: scene0003.yaml, target: Can1, attempt: 5}
  - {id: fetch-box-0004, problem: problem0004.yaml, scene: scene0004.yaml, target: Can1, attempt: 9}
  - {id: fetch-box-0005, problem: problem0005.yaml, scene: scene0005.yaml, target: Can1, attempt: 11}
  - {id: fetch-box-0006, problem: problem0006.yaml, scene: scene0006.yaml, target: Can1, attempt: 14}
  - {id: fetch-box-0007, problem: problem0007.yaml, scene: scene0007.yaml, target: Can1, attempt: 15}
  - {id: fetch-box-0008, problem: problem0008.yaml, scene: scene0008.yaml, target: Can1, attempt: 17}
  - {id: fetch-box-0009, problem: problem0009.yaml, scene: scene0009.yaml, target: Can1, attempt: 19}
  - {id: fetch-box-0010, problem: problem0010.yaml, scene: scene0010.yaml, target: Can1, attempt: 20}
  - {id: fetch-box-0011, problem: problem0011.yaml, scene: scene0011.yaml, target: Can1, attempt: 21}
  - {id: fetch-box-0012, problem: problem0012.yaml, scene: scene0012.yaml, target: Can1, attempt: 25}
  - {id: fetch-box-0013, problem: problem0013.yaml, scene: scene0013.yaml, target: Can1, attempt: 29}
  - {id: fetch-box-0014, problem: problem0014.yaml, scene: scene0014.yaml, target: Can1, attempt: 30}
  - {id: fetch-box-0015, problem: problem0015.yaml, scene: scene0015.yaml, target: Can1, attempt: 32}
  - {id: fetch-box-0016, problem: problem0016.yaml, scene: scene0016.yaml, target: Can1, attempt: 34}
  - {id: fetch-box-0017, problem: problem0017.yaml, scene: scene0017.yaml, target: Can1, attempt: 35}
  - {id: fetch-box-0018, problem: problem0018.yaml, scene: scene0018.yaml, target: Can1, attempt: 37}
  - {id: fetch-box-0019, problem: problem0019.yaml, scene: scene0019.yaml, target: Can1, attempt: 38}
  - {id: fetch-box-0020, problem: problem0020.yaml, scene: scene0020.yaml, target: Can1, attempt: 41}
rejections:
  - {attempt: 1, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 3, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 4, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 6, reason: octomap_collision, detail: 'goal at 0.02 m: elbow_flex_link touches the octomap'}
  - {attempt: 7, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 8, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 10, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 12, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 13, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 16, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 18, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 22, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 23, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 24, reason: octomap_collision, detail: 'goal at 0.02 m: upperarm_roll_link touches the octomap'}
  - {attempt: 26, reason: no_ik, detail: 'Can1: out of reach (triage)'}
  - {attempt: 27, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 28, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 31, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 33, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 36, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 39, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 40, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
