# Baxter, planning for the right arm (7 DOF); the left arm holds its start pose.
# Model: MotionBenchMaker's (robowflex_resources), fetched into the cache at setup.
name: baxter_right
identity: baxter          # one robot with baxter_left.yaml (its other arm)
urdf: "{models}/baxter/baxter.urdf"
srdf: "{models}/baxter/baxter.srdf"
group: right_arm
joints: [right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2]
other_joints: {left_s0: -0.00345, left_s1: 0.01189, left_e0: 0.00422, left_e1: 1.39861, left_w0: 0.01457, left_w1: 0.23892, left_w2: 0.00077}
end_effector: right_gripper
# The arms-down start of the benchmark's Baxter problems.
home: [0.00115, 0.01457, 0.0023, 1.41586, -0.00115, 0.2531, -0.18868]
projection_joints: [right_s0, right_s1]
allowed_collisions: srdf
