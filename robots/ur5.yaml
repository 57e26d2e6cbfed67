# Universal Robots UR5 (6 DOF) with a Robotiq 85 gripper, as in MotionBenchMaker's UR5 problems.
# Model: MotionBenchMaker's (robowflex_resources), fetched into the cache at setup.
# The root link, offset_link, is the problems' world frame; the arm's base_link sits
# 0.9144 m above it, turned by 1.57 rad about z.
name: ur5
urdf: "{models}/ur5/ur5.urdf"
srdf: "{models}/ur5/ur5.srdf"
group: manipulator        # MoveIt's group: a chain in this SRDF, so the joints are listed
# The order of VAMP's UR5 model (vamp/robots/ur5.hh), which is also MoveIt's.
joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
other_joints: {}          # the gripper's joints are fixed in this URDF
end_effector: robotiq_85_base_link   # VAMP's end effector
# The start of most published problems.
home: [1.57, -1.5707, 0.0, -1.5707, -1.57, 3.14]
projection_joints: [shoulder_pan_joint, shoulder_lift_joint]
allowed_collisions: srdf
