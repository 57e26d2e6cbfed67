# Written by `hyperplan problems generate`; see README.md.
command: hyperplan problems generate --robot baxter --class table --count 20 --seed 0 --ik-restarts 30 --max-attempts 500 --out scenes/generated/baxter/table
robot: baxter
robot_file: ../../../../robots/baxter_left.yaml
class: table
class_file: ../../../classes/table.yaml
seed: 0
count: 20
solvability_check: none
ik_restarts: 30
max_attempts: 500
attempts: 142
rejected:
  start_in_collision: 108
  no_ik: 14
  goal_after_rounding: 0
  not_solvable: 0
instances:
  - {id: baxter-table-0001, problem: problem0001.yaml, scene: scene0001.yaml, target: Can1, attempt: 8}
  - {id: baxter-table-0002, problem: problem0002.yaml, scene: scene0002.yaml, target: Can1, attempt: 13}
  - {id: baxter-table-0003, problem: problem0003.yaml, scene: scene0003.yaml, target: Can1, attempt: 14}
  - {id: baxter-table-0004, problem: problem0004.yaml, scene: scene0004.yaml, target: Can1, attempt: 32}
  - {id: baxter-table-0005, problem: problem0005.yaml, scene: scene0005.yaml, target: Can1, attempt: 35}
  - {id: baxter-table-0006, problem: problem0006.yaml, scene: scene0006.yaml, target: Can1, attempt: 36}
  - {id: baxter-table-0007, problem: problem0007.yaml, scene: scene0007.yaml, target: Can1, attempt: 37}
  - {id: baxter-table-0008, problem: problem0008.yaml, scene: scene0008.yaml, target: Can1, attempt: 50}
  - {id: baxter-table-0009, problem: problem0009.yaml, scene: scene0009.yaml, target: Can1, attempt: 71}
  - {id: baxter-table-0010, problem: problem0010.yaml, scene: scene0010.yaml, target: Can1, attempt: 83}
  - {id: baxter-table-0011, problem: problem0011.yaml, scene: scene0011.yaml, target: Can1, attempt: 92}
  - {id: baxter-table-0012, problem: problem0012.yaml, scene: scene0012.yaml, target: Can1, attempt: 98}
  - {id: baxter-table-0013, problem: problem0013.yaml, scene: scene0013.yaml, target: Can1, attempt: 99}
  - {id: baxter-table-0014, problem: problem0014.yaml, scene: scene0014.yaml, target: Can1, attempt: 101}
  - {id: baxter-table-0015, problem: problem0015.yaml, scene: scene0015.yaml, target: Can1, attempt: 105}
  - {id: baxter-table-0016, problem: problem0016.yaml, scene: scene0016.yaml, target: Can1, attempt: 120}
  - {id: baxter-table-0017, problem: problem0017.yaml, scene: scene0017.yaml, target: Can1, attempt: 127}
  - {id: baxter-table-0018, problem: problem0018.yaml, scene: scene0018.yaml, target: Can1, attempt: 130}
  - {id: baxter-table-0019, problem: problem0019.yaml, scene: scene0019.yaml, target: Can1, attempt: 139}
  - {id: baxter-table-0020, problem: problem0020.yaml, scene: scene0020.yaml, target: Can1, attempt: 141}
rejections:
  - {attempt: 0, reason: start_in_collision, detail: left_upper_forearm touches table_top}
  - {attempt: 1, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 2, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 3, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 4, reason: start_in_collision, detail: right_lower_elbow touches table_top}
  - {attempt: 5, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 6, reason: start_in_collision, detail: left_upper_elbow_visual touches table_top}
  - {attempt: 7, reason: start_in_collision, detail: left_upper_elbow_visual touches table_top}
  - {attempt: 9, reason: start_in_collision, detail: right_upper_elbow_visual touches Object4}
  - {attempt: 10, reason: start_in_collision, detail: right_lower_elbow touches table_top}
  - {attempt: 11, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 12, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 15, reason: start_in_collision, detail: left_upper_elbow_visual touches table_top}
  - {attempt: 16, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 17, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 18, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 19, reason: start_in_collision, detail: right_upper_forearm touches table_top}
  - {attempt: 20, reason: start_in_collision, detail: left_upper_forearm touches table_top}
  - {attempt: 21, reason: start_in_collision, detail: left_upper_forearm touches table_top}
  - {attempt: 22, reason: start_in_collision, detail: right_lower_elbow touches table_top}
  - {attempt: 23, reason: start_in_collision, detail: right_upper_forearm touches table_top}
  - {attempt: 24, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 25, reason: start_in_collision, detail: left_upper_elbow_visual touches table_top}
  - {attempt: 26, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 27, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 28, reason: start_in_collision, detail: right_upper_forearm touches table_top}
  - {attempt: 29, reason: start_in_collision, detail: right_upper_forearm touches table_top}
  - {attempt: 30, reason: start_in_collision, detail: right_lower_elbow touches table_top}
  - {attempt: 31, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 33, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 34, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 38, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 39, reason: start_in_collision, detail: left_upper_elbow_visual touches table_top}
  - {attempt: 40, reason: start_in_collision, detail: left_upper_forearm touches table_top}
  - {attempt: 41, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 42, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 43, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 44, reason: start_in_collision, detail: right_lower_elbow touches table_top}
  - {attempt: 45, reason: start_in_collision, detail: left_upper_forearm touches table_top}
  - {attempt: 46, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 47, reason: start_in_collision, detail: left_upper_elbow_visual touches table_top}
  - {attempt: 48, reason: start_in_collision, detail: left_upper_forearm touches table_top}
  - {attempt: 49, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 51, reason: start_in_collision, detail: right_upper_elbow_visual touches Object4}
  - {attempt: 52, reason: start_in_collision, detail: right_lower_elbow touches table_top}
  - {attempt: 53, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 54, reason: start_in_collision, detail: left_upper_forearm touches table_top}
  - {attempt: 55, reason: no_ik, detail: 'Can1: out of reach (triage)'}
  - {attempt: 56, reason: start_in_collision, detail: right_upper_forearm touches table_top}
  - {attempt: 57, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 58, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 59, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 60, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 61, reason: start_in_collision, detail: left_upper_elbow_visual touches table_top}
  - {attempt: 62, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 63, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 64, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 65, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 66, reason: start_in_collision, detail: right_lower_elbow touches table_top}
  - {attempt: 67, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 68, reason: start_in_collision, detail: right_lower_elbow touches table_top}
  - {attempt: 69, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 70, reason: no_ik, detail: 'Can1: out of reach (triage)'}
  - {attempt: 72, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 73, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 74, reason: start_in_collision, detail: right_lower_elbow touches table_top}
  - {attempt: 75, reason: start_in_collision, detail: right_upper_forearm touches table_top}
  - {attempt: 76, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 77, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 78, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 79, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 80, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 81, reason: start_in_collision, detail: right_lower_elbow touches table_top}
  - {attempt: 82, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 84, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 85, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 86, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 87, reason: start_in_collision, detail: left_upper_forearm touches table_top}
  - {attempt: 88, reason: start_in_collision, detail: left_upper_elbow_visual touches table_top}
  - {attempt: 89, reason: start_in_collision, detail: left_upper_elbow_visual touches table_top}
  - {attempt: 90, reason: start_in_collision, detail: right_upper_forearm touches table_top}
  - {attempt: 91, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 93, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 94, reason: start_in_collision, detail: right_lower_elbow touches table_top}
  - {attempt: 95, reason: start_in_collision, detail: right_upper_forearm touches table_top}
  - {attempt: 96, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 97, reason: start_in_collision, detail: right_upper_forearm touches table_top}
  - {attempt: 100, reason: start_in_collision, detail: right_lower_elbow touches table_top}
  - {attempt: 102, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 103, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 104, reason: start_in_collision, detail: right_upper_forearm touches table_top}
  - {attempt: 106, reason: start_in_collision, detail: left_upper_elbow_visual touches table_top}
  - {attempt: 107, reason: start_in_collision, detail: left_upper_elbow_visual touches table_top}
  - {attempt: 108, reason: start_in_collision, detail: right_lower_elbow touches table_top}
  - {attempt: 109, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 110, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 111, reason: start_in_collision, detail: left_upper_forearm touches table_top}
  - {attempt: 112, reason: start_in_collision, detail: left_upper_elbow_visual touches table_top}
  - {attempt: 113, reason: start_in_collision, detail: left_upper_forearm touches table_top}
  - {attempt: 114, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 115, reason: start_in_collision, detail: left_upper_elbow_visual touches table_top}
  - {attempt: 116, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 117, reason: start_in_collision, detail: left_upper_elbow_visual touches table_top}
  - {attempt: 118, reason: no_ik, detail: 'Can1: no collision-free pose within 0.0001 m, 0.003 rad in 30 restarts'}
  - {attempt: 119, reason: start_in_collision, detail: left_upper_elbow_visual touches table_top}
  - {attempt: 121, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 122, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 123, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 124, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 125, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 126, reason: start_in_collision, detail: left_upper_forearm touches table_top}
  - {attempt: 128, reason: start_in_collision, detail: right_lower_elbow touches table_top}
  - {attempt: 129, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 131, reason: start_in_collision, detail: right_lower_elbow touches table_top}
  - {attempt: 132, reason: start_in_collision, detail: right_lower_elbow touches table_top}
  - {attempt: 133, reason: start_in_collision, detail: left_upper_elbow_visual touches table_top}
  - {attempt: 134, reason: start_in_collision, detail: left_lower_elbow touches table_top}
  - {attempt: 135, reason: no_ik, detail: 'Can1: out of reach (triage)'}
  - {attempt: 136, reason: start_in_collision, detail: right_lower_elbow touches table_top}
  - {attempt: 137, reason: start_in_collision, detail: left_upper_elbow_visual touches table_top}
  - {attempt: 138, reason: start_in_collision, detail: right_upper_elbow_visual touches table_top}
  - {attempt: 140, reason: start_in_collision, detail: left_lower_elbow touches table_top}
