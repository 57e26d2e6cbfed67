# Fetch as MotionBenchMaker checked its published problems: the same robot file as fetch.yaml,
# with the collision geometry of MBM's model where the cached (VAMP) URDF simplified it.
# The cached fetch.urdf (vamp-planner 0.6.4 sdist) replaces the head's collision mesh with a
# 0.2 m sphere, and the torso's with part of it (torso_lift_link_split_1.stl) plus a 0.082 m
# sphere on an extra link, torso_lift_link_collision_2 (whose SRDF pair with shoulder_lift_link
# is misspelt "torso_link_link_collision_2", so it is not disabled). Those spheres reach further
# than the meshes: 14 of MBM's 700 published Fetch problems have a start or goal in collision
# for fetch.yaml, none for this file (docs/motionbenchmaker.md). The original meshes ship in the cache.
name: fetch_mbm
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
collision_meshes:
  head_pan_link: "{models}/fetch/meshes/head_pan_link_collision.STL"
  torso_lift_link: "{models}/fetch/meshes/torso_lift_link_collision.STL"
  torso_lift_link_collision_2: null
