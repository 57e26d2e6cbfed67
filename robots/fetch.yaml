# Fetch mobile manipulator, planning for arm + torso (8 DOF), as in the paper.
# Model: MotionBenchMaker's (robowflex_resources), fetched into the cache at setup.
name: fetch
urdf: "{models}/fetch/fetch.urdf"
srdf: "{models}/fetch/fetch.srdf"
group: arm_with_torso
joints: [torso_lift_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint,
         elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint]
# Roll joints are continuous on the robot; the URDF clips them at +-3.14159,
# which puts published goals at exactly +-pi out of bounds.
continuous: [upperarm_roll_joint, forearm_roll_joint, wrist_roll_joint]
other_joints: {}        # every other joint of this URDF is fixed
end_effector: gripper_link
# The benchmark's "tuck" start.
home: [0.1, 1.32, 1.4, -0.2, 1.72, 0.0, 1.66, 0.0]
projection_joints: [shoulder_pan_joint, shoulder_lift_joint]
allowed_collisions: srdf
