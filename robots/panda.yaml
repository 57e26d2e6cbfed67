# Franka Emika Panda arm (7 DOF) with its hand, as in MotionBenchMaker's Panda problems.
# Model: MotionBenchMaker's (robowflex_resources), fetched into the cache at setup.
name: panda
urdf: "{models}/panda/panda.urdf"
srdf: "{models}/panda/panda.srdf"
group: panda_arm          # MoveIt's group: a chain in this SRDF, so the joints are listed
# The order of VAMP's Panda model (vamp/robots/panda.hh), which is also MoveIt's.
joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
other_joints: {}          # the fingers are fixed joints in this URDF
# The point between the fingers: VAMP's end effector, and where a grasp is aimed.
end_effector: panda_grasptarget
# The SRDF's "ready" pose, the start of most published problems.
home: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
projection_joints: [panda_joint1, panda_joint2]
allowed_collisions: srdf
