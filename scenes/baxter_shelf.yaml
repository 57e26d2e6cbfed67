# The shelf scene (shelf.yaml) placed where Baxter stands for it in
# MotionBenchMaker: objects in Baxter's base frame = base_offset · object pose
# (the convention checked against MBM's published Baxter problems; see
# hyperplan/problems/classes.py). Left arm, ee offset (0, 0, -0.25), quat
# (0, -0.707, 0, 0.707). Can1 stands 1.3 m ahead of the base: its front grasp
# pose (1.35 m) is out of the left arm's reach (~1.25 m with the gripper level),
# so the generated Baxter shelf problems grasp the front can Can3 instead
# (scenes/classes/shelf.yaml, scenes/generated/baxter/shelf/).
name: baxter_shelf
include: shelf.yaml
base_offset: {position: [0.4, 0, -0.7]}
