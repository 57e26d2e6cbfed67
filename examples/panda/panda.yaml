# Franka Emika Panda (7 DOF) as a robot of your own would be added: without an
# SRDF, so its allowed collisions are computed. Its URDF and meshes come from
# the PyPI sdist the model cache is filled from (`hyperplan fetch-models`).
# Used by docs/own-robot.md. The shipped robots/panda.yaml
# is the same arm with the SRDF's pairs.
name: panda
urdf: "{models}/panda/panda.urdf"
joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
other_joints: {}                 # every other joint of this URDF is fixed
end_effector: panda_hand
home: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
projection_joints: [panda_joint1, panda_joint2]
# computed by `hyperplan robot allowed-collisions examples/panda/panda.yaml --output examples/panda/allowed.yaml`
allowed_collisions: allowed.yaml
