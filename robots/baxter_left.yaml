# Baxter, planning for the left arm (7 DOF); the right arm holds its start pose.
# Model: MotionBenchMaker's (robowflex_resources), fetched into the cache at setup.
name: baxter_left
identity: baxter          # one robot with baxter_right.yaml (its other arm)
urdf: "{models}/baxter/baxter.urdf"
srdf: "{models}/baxter/baxter.srdf"
group: left_arm
joints: [left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2]
other_joints: {right_s0: 0.00115, right_s1: 0.01457, right_e0: 0.0023, right_e1: 1.41586, right_w0: -0.00115, right_w1: 0.2531, right_w2: -0.18868}
end_effector: left_gripper
# The arms-down start of the benchmark's Baxter problems.
home: [-0.00345, 0.01189, 0.00422, 1.39861, 0.01457, 0.23892, 0.00077]
projection_joints: [left_s0, left_s1]
allowed_collisions: srdf
