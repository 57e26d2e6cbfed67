# Written by `hyperplan problems generate`; see README.md.
command: 'hyperplan problems generate --robot fetch --class tall --count 20 --seed 0 --ik-restarts 30 --max-attempts 500 --valid-in spheres,vamp --output scenes/generated/fetch/tall'
robot: fetch
robot_file: ../../../../robots/fetch.yaml
class: tall
class_file: ../../../classes/tall.yaml
seed: 0
count: 20
solvability_check: none
ik_restarts: 30
max_attempts: 500
octomap_check: 0.02
valid_in: [mesh, spheres, vamp]
attempts: 40
rejected:
  start_in_collision: 0
  no_ik: 13
  goal_after_rounding: 0
  octomap_collision: 7
  spheres_collision: 0
  vamp_collision: 0
  not_solvable: 0
instances:
  - {id: fetch-tall-0001, problem: problem0001.yaml, scene: scene0001.yaml, target: Can7, attempt: 1}
  - {id: fetch-tall-0002, problem: problem0002.yaml, scene: scene0002.yaml, target: Can7, attempt: 3}
  - {id: fetch-tall-0003, problem: problem0003.yaml, scene: scene0003.yaml, target: Can4, attempt: 4}
  - {id: fetch-tall-0004, problem: problem0004.yaml, scene: scene0004.yaml, target: Can1, attempt: 7}
  - {id: fetch-tall-0005, problem: problem0005.yaml, scene: scene0005.yaml, target: Can7, attempt: 8}
  - {id: fetch-tall-0006, problem: problem0006.yaml, scene: scene0006.yaml, target: Can4, attempt: 9}
  - {id: fetch-tall-0007, problem: problem0007.yaml, scene: scene0007.yaml, target: Can4, attempt: 11}
  - {id: fetch-tall-0008, problem: problem0008.yaml, scene: scene0008.yaml, target: Can4, attempt: 12}
  - {id: fetch-tall-0009, problem: problem0009.yaml, scene: scene0009.yaml, target: Can1, attempt: 15}
  - {id: fetch-tall-0010, problem: problem0010.yaml, scene: scene0010.yaml, target: Can4, attempt: 19}
  - {id: fetch-tall-0011, problem: problem0011.yaml, scene: scene0011.yaml, target: Can4, attempt: 21}
  - {id: fetch-tall-0012, problem: problem0012.yaml, scene: scene0012.yaml, target: Can7, attempt: 25}
  - {id: fetch-tall-0013, problem: problem0013.yaml, scene: scene0013.yaml, target: Can4, attempt: 26}
  - {id: fetch-tall-0014, problem: problem0014.yaml, scene: scene0014.yaml, target: Can4, attempt: 27}
  - {id: fetch-tall-0015, problem: problem0015.yaml, scene: scene0015.yaml, target: Can7, attempt: 29}
  - {id: fetch-tall-0016, problem: problem0016.yaml, scene: scene0016.yaml, target: Can4, attempt: 30}
  - {id: fetch-tall-0017, problem: problem0017.yaml, scene: scene0017.yaml, target: Can7, attempt: 33}
  - {id: fetch-tall-0018, problem: problem0018.yaml, scene: scene0018.yaml, target: Can4, attempt: 37}
  - {id: fetch-tall-0019, problem: problem0019.yaml, scene: scene0019.yaml, target: Can7, attempt: 38}
  - {id: fetch-tall-0020, problem: problem0020.yaml, scene: scene0020.yaml, target: Can4, attempt: 39}
rejections:
  - {attempt: 0, reason: octomap_collision, detail: 'goal at 0.02 m: gripper_link touches the octomap'}
  - {attempt: 2, reason: no_ik, detail: 'Can7: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 5, reason: no_ik, detail: 'Can7: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 6, reason: no_ik, detail: 'Can4: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 10, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 13, reason: octomap_collision, detail: 'goal at 0.02 m: gripper_link touches the octomap'}
  - {attempt: 14, reason: no_ik, detail: 'Can4: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 16, reason: no_ik, detail: 'Can4: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 17, reason: no_ik, detail: 'Can4: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 18, reason: no_ik, detail: 'Can4: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 20, reason: no_ik, detail: 'Can7: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 22, reason: octomap_collision, detail: 'goal at 0.02 m: forearm_roll_link touches the octomap'}
  - {attempt: 23, reason: octomap_collision, detail: 'goal at 0.02 m: r_gripper_finger_link touches the octomap'}
  - {attempt: 24, reason: octomap_collision, detail: 'goal at 0.02 m: wrist_flex_link touches the octomap'}
  - {attempt: 28, reason: no_ik, detail: 'Can4: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 31, reason: no_ik, detail: 'Can4: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 32, reason: no_ik, detail: 'Can7: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 34, reason: octomap_collision, detail: 'goal at 0.02 m: upperarm_roll_link touches the octomap'}
  - {attempt: 35, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 36, reason: octomap_collision, detail: 'goal at 0.02 m: upperarm_roll_link touches the octomap'}
