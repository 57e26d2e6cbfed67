# Written by `hyperplan problems generate`; see README.md.
command: hyperplan problems generate --robot baxter --class box --count 20 --seed 0 --solve-time 10 --ik-restarts 30 --max-attempts 800 --out scenes/generated/baxter/box
robot: baxter
robot_file: ../../../../robots/baxter_right.yaml
class: box
class_file: ../../../classes/box.yaml
seed: 0
count: 20
solve_time: 10.0
ik_restarts: 30
max_attempts: 800
attempts: 475
rejected:
  start_in_collision: 127
  no_ik: 328
  goal_after_rounding: 0
  not_solved: 0
instances:
  - {id: baxter-box-0001, problem: problem0001.yaml, scene: scene0001.yaml, target: Can1, attempt: 28}
  - {id: baxter-box-0002, problem: problem0002.yaml, scene: scene0002.yaml, target: Can1, attempt: 68}
  - {id: baxter-box-0003, problem: problem0003.yaml, scene: scene0003.yaml, target: Can1, attempt: 75}
  - {id: baxter-box-0004, problem: problem0004.yaml, scene: scene0004.yaml, target: Can1, attempt: 109}
  - {id: baxter-box-0005, problem: problem0005.yaml, scene: scene0005.yaml, target: Can1, attempt: 128}
  - {id: baxter-box-0006, problem: problem0006.yaml, scene: scene0006.yaml, target: Can1, attempt: 158}
  - {id: baxter-box-0007, problem: problem0007.yaml, scene: scene0007.yaml, target: Can1, attempt: 161}
  - {id: baxter-box-0008, problem: problem0008.yaml, scene: scene0008.yaml, target: Can1, attempt: 173}
  - {id: baxter-box-0009, problem: problem0009.yaml, scene: scene0009.yaml, target: Can1, attempt: 182}
  - {id: baxter-box-0010, problem: problem0010.yaml, scene: scene0010.yaml, target: Can1, attempt: 228}
  - {id: baxter-box-0011, problem: problem0011.yaml, scene: scene0011.yaml, target: Can1, attempt: 275}
  - {id: baxter-box-0012, problem: problem0012.yaml, scene: scene0012.yaml, target: Can1, attempt: 285}
  - {id: baxter-box-0013, problem: problem0013.yaml, scene: scene0013.yaml, target: Can1, attempt: 306}
  - {id: baxter-box-0014, problem: problem0014.yaml, scene: scene0014.yaml, target: Can1, attempt: 351}
  - {id: baxter-box-0015, problem: problem0015.yaml, scene: scene0015.yaml, target: Can1, attempt: 369}
  - {id: baxter-box-0016, problem: problem0016.yaml, scene: scene0016.yaml, target: Can1, attempt: 374}
  - {id: baxter-box-0017, problem: problem0017.yaml, scene: scene0017.yaml, target: Can1, attempt: 446}
  - {id: baxter-box-0018, problem: problem0018.yaml, scene: scene0018.yaml, target: Can1, attempt: 458}
  - {id: baxter-box-0019, problem: problem0019.yaml, scene: scene0019.yaml, target: Can1, attempt: 461}
  - {id: baxter-box-0020, problem: problem0020.yaml, scene: scene0020.yaml, target: Can1, attempt: 474}
