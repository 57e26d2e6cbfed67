# Written by `hyperplan problems generate`; see README.md.
command: 'hyperplan problems generate --robot baxter --class tall --count 20 --seed 0 --ik-restarts 30 --max-attempts 500 --valid-in spheres,vamp --output scenes/generated/baxter/tall'
robot: baxter
robot_file: ../../../../robots/baxter_left.yaml
class: tall
class_file: ../../../classes/tall.yaml
seed: 0
count: 20
solvability_check: none
ik_restarts: 30
max_attempts: 500
octomap_check: 0.02
valid_in: [mesh, spheres, vamp]
attempts: 46
rejected:
  start_in_collision: 1
  no_ik: 22
  goal_after_rounding: 0
  octomap_collision: 3
  spheres_collision: 0
  vamp_collision: 0
  not_solvable: 0
instances:
  - {id: baxter-tall-0001, problem: problem0001.yaml, scene: scene0001.yaml, target: Can6, attempt: 0}
  - {id: baxter-tall-0002, problem: problem0002.yaml, scene: scene0002.yaml, target: Can9, attempt: 2}
  - {id: baxter-tall-0003, problem: problem0003.yaml, scene: scene0003.yaml, target: Can9, attempt: 5}
  - {id: baxter-tall-0004, problem: problem0004.yaml, scene: scene0004.yaml, target: Can3, attempt: 7}
  - {id: baxter-tall-0005, problem: problem0005.yaml, scene: scene0005.yaml, target: Can9, attempt: 8}
  - {id: baxter-tall-0006, problem: problem0006.yaml, scene: scene0006.yaml, target: Can6, attempt: 14}
  - {id: baxter-tall-0007, problem: problem0007.yaml, scene: scene0007.yaml, target: Can3, attempt: 15}
  - {id: baxter-tall-0008, problem: problem0008.yaml, scene: scene0008.yaml, target: Can9, attempt: 20}
  - {id: baxter-tall-0009, problem: problem0009.yaml, scene: scene0009.yaml, target: Can9, attempt: 25}
  - {id: baxter-tall-0010, problem: problem0010.yaml, scene: scene0010.yaml, target: Can6, attempt: 26}
  - {id: baxter-tall-0011, problem: problem0011.yaml, scene: scene0011.yaml, target: Can9, attempt: 32}
  - {id: baxter-tall-0012, problem: problem0012.yaml, scene: scene0012.yaml, target: Can9, attempt: 33}
  - {id: baxter-tall-0013, problem: problem0013.yaml, scene: scene0013.yaml, target: Can3, attempt: 34}
  - {id: baxter-tall-0014, problem: problem0014.yaml, scene: scene0014.yaml, target: Can3, attempt: 35}
  - {id: baxter-tall-0015, problem: problem0015.yaml, scene: scene0015.yaml, target: Can6, attempt: 37}
  - {id: baxter-tall-0016, problem: problem0016.yaml, scene: scene0016.yaml, target: Can6, attempt: 39}
  - {id: baxter-tall-0017, problem: problem0017.yaml, scene: scene0017.yaml, target: Can3, attempt: 40}
  - {id: baxter-tall-0018, problem: problem0018.yaml, scene: scene0018.yaml, target: Can9, attempt: 42}
  - {id: baxter-tall-0019, problem: problem0019.yaml, scene: scene0019.yaml, target: Can6, attempt: 43}
  - {id: baxter-tall-0020, problem: problem0020.yaml, scene: scene0020.yaml, target: Can3, attempt: 45}
rejections:
  - {attempt: 1, reason: no_ik, detail: 'Can9: out of reach (triage)'}
  - {attempt: 3, reason: no_ik, detail: 'Can9: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 4, reason: no_ik, detail: 'Can6: out of reach (triage)'}
  - {attempt: 6, reason: no_ik, detail: 'Can6: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 9, reason: no_ik, detail: 'Can6: out of reach (triage)'}
  - {attempt: 10, reason: no_ik, detail: 'Can3: out of reach (triage)'}
  - {attempt: 11, reason: no_ik, detail: 'Can6: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 12, reason: no_ik, detail: 'Can6: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 13, reason: no_ik, detail: 'Can6: out of reach (triage)'}
  - {attempt: 16, reason: no_ik, detail: 'Can6: out of reach (triage)'}
  - {attempt: 17, reason: no_ik, detail: 'Can6: out of reach (triage)'}
  - {attempt: 18, reason: no_ik, detail: 'Can6: out of reach (triage)'}
  - {attempt: 19, reason: no_ik, detail: 'Can6: out of reach (triage)'}
  - {attempt: 21, reason: no_ik, detail: 'Can6: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 22, reason: no_ik, detail: 'Can6: out of reach (triage)'}
  - {attempt: 23, reason: no_ik, detail: 'Can3: out of reach (triage)'}
  - {attempt: 24, reason: octomap_collision, detail: 'goal at 0.02 m: left_gripper_base touches the octomap'}
  - {attempt: 27, reason: no_ik, detail: 'Can6: out of reach (triage)'}
  - {attempt: 28, reason: no_ik, detail: 'Can6: out of reach (triage)'}
  - {attempt: 29, reason: octomap_collision, detail: 'goal at 0.02 m: left_gripper_base touches the octomap'}
  - {attempt: 30, reason: no_ik, detail: 'Can6: no collision-free pose within 0.01 m, 0.01 rad in 30 restarts'}
  - {attempt: 31, reason: no_ik, detail: 'Can6: out of reach (triage)'}
  - {attempt: 36, reason: no_ik, detail: 'Can9: out of reach (triage)'}
  - {attempt: 38, reason: start_in_collision, detail: left_upper_forearm_visual touches shelf_middle_bottom}
  - {attempt: 41, reason: octomap_collision, detail: 'goal at 0.02 m: left_gripper_base touches the octomap'}
  - {attempt: 44, reason: no_ik, detail: 'Can9: out of reach (triage)'}
