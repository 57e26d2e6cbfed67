# Written by `hyperplan problems generate`; see README.md.
command: 'hyperplan problems generate --robot fetch --class narrow --count 20 --seed 0 --ik-restarts 30 --max-attempts 500 --valid-in spheres,vamp --output scenes/generated/fetch/narrow'
robot: fetch
robot_file: ../../../../robots/fetch.yaml
class: narrow
class_file: ../../../classes/narrow.yaml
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
  no_ik: 33
  goal_after_rounding: 0
  octomap_collision: 11
  spheres_collision: 0
  vamp_collision: 0
  not_solvable: 0
instances:
  - {id: fetch-narrow-0001, problem: problem0001.yaml, scene: scene0001.yaml, target: Can9, attempt: 1}
  - {id: fetch-narrow-0002, problem: problem0002.yaml, scene: scene0002.yaml, target: Can5, attempt: 2}
  - {id: fetch-narrow-0003, problem: problem0003.yaml, scene: scene0003.yaml, target: Can7, attempt: 8}
  - {id: fetch-narrow-0004, problem: problem0004.yaml, scene: scene0004.yaml, target: Can1, attempt: 9}
  - {id: fetch-narrow-0005, problem: problem0005.yaml, scene: scene0005.yaml, target: Can5, attempt: 14}
  - {id: fetch-narrow-0006, problem: problem0006.yaml, scene: scene0006.yaml, target: Can9, attempt: 17}
  - {id: fetch-narrow-0007, problem: problem0007.yaml, scene: scene0007.yaml, target: Can3, attempt: 21}
  - {id: fetch-narrow-0008, problem: problem0008.yaml, scene: scene0008.yaml, target: Can3, attempt: 22}
  - {id: fetch-narrow-0009, problem: problem0009.yaml, scene: scene0009.yaml, target: Can1, attempt: 25}
  - {id: fetch-narrow-0010, problem: problem0010.yaml, scene: scene0010.yaml, target: Can5, attempt: 26}
  - {id: fetch-narrow-0011, problem: problem0011.yaml, scene: scene0011.yaml, target: Can5, attempt: 28}
  - {id: fetch-narrow-0012, problem: problem0012.yaml, scene: scene0012.yaml, target: Can7, attempt: 38}
  - {id: fetch-narrow-0013, problem: problem0013.yaml, scene: scene0013.yaml, target: Can7, attempt: 49}
  - {id: fetch-narrow-0014, problem: problem0014.yaml, scene: scene0014.yaml, target: Can7, attempt: 50}
  - {id: fetch-narrow-0015, problem: problem0015.yaml, scene: scene0015.yaml, target: Can3, attempt: 52}
  - {id: fetch-narrow-0016, problem: problem0016.yaml, scene: scene0016.yaml, target: Can7, attempt: 54}
  - {id: fetch-narrow-0017, problem: problem0017.yaml, scene: scene0017.yaml, target: Can7, attempt: 56}
  - {id: fetch-narrow-0018, problem: problem0018.yaml, scene: scene0018.yaml, target: Can7, attempt: 59}
  - {id: fetch-narrow-0019, problem: problem0019.yaml, scene: scene0019.yaml, target: Can5, attempt: 61}
  - {id: fetch-narrow-0020, problem: problem0020.yaml, scene: scene0020.yaml, target: Can9, attempt: 63}
rejections:
  - {attempt: 0, reason: no_ik, detail: 'Can9: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 3, reason: octomap_collision, detail: 'goal at 0.02 m: gripper_link touches the octomap'}
  - {attempt: 4, reason: octomap_collision, detail: 'goal at 0.02 m: gripper_link touches the octomap'}
  - {attempt: 5, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 6, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 7, reason: no_ik, detail: 'Can7: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 10, reason: no_ik, detail: 'Can7: out of reach (triage)'}
  - {attempt: 11, reason: no_ik, detail: 'Can9: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 12, reason: no_ik, detail: 'Can5: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 13, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 15, reason: octomap_collision, detail: 'goal at 0.02 m: gripper_link touches the octomap'}
  - {attempt: 16, reason: no_ik, detail: 'Can7: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 18, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 19, reason: no_ik, detail: 'Can7: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 20, reason: no_ik, detail: 'Can5: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 23, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 24, reason: no_ik, detail: 'Can7: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 27, reason: octomap_collision, detail: 'goal at 0.02 m: wrist_flex_link touches the octomap'}
  - {attempt: 29, reason: no_ik, detail: 'Can5: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 30, reason: no_ik, detail: 'Can5: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 31, reason: no_ik, detail: 'Can9: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 32, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 33, reason: no_ik, detail: 'Can3: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 34, reason: no_ik, detail: 'Can9: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 35, reason: no_ik, detail: 'Can3: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 36, reason: no_ik, detail: 'Can9: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 37, reason: no_ik, detail: 'Can3: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 39, reason: octomap_collision, detail: 'goal at 0.02 m: wrist_flex_link touches the octomap'}
  - {attempt: 40, reason: no_ik, detail: 'Can3: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 41, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 42, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 43, reason: no_ik, detail: 'Can9: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 44, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 45, reason: no_ik, detail: 'Can9: out of reach (triage)'}
  - {attempt: 46, reason: no_ik, detail: 'Can1: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 47, reason: no_ik, detail: 'Can9: out of reach (triage)'}
  - {attempt: 48, reason: octomap_collision, detail: 'goal at 0.02 m: gripper_link touches the octomap'}
  - {attempt: 51, reason: no_ik, detail: 'Can9: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 53, reason: no_ik, detail: 'Can7: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 55, reason: octomap_collision, detail: 'goal at 0.02 m: wrist_flex_link touches the octomap'}
  - {attempt: 57, reason: octomap_collision, detail: 'goal at 0.02 m: wrist_flex_link touches the octomap'}
  - {attempt: 58, reason: octomap_collision, detail: 'goal at 0.02 m: gripper_link touches the octomap'}
  - {attempt: 60, reason: octomap_collision, detail: 'goal at 0.02 m: gripper_link touches the octomap'}
  - {attempt: 62, reason: octomap_collision, detail: 'goal at 0.02 m: wrist_flex_link touches the octomap'}
