# The box scene (box.yaml, nominal pose) placed where Baxter stands for it in
# MotionBenchMaker: objects in Baxter's base frame = base_offset · object pose
# (the convention checked against MBM's published Baxter problems; see
# hyperplan/problems/classes.py). Baxter grasps with the right arm here
# (robots/baxter_right.yaml; ee offset (0, 0, -0.15), quat (0, -0.707, 0, 0.707)).
# At this nominal pose the right forearm at home touches side_front: in MBM as
# here, instances come from the sampled variation (scenes/classes/box.yaml),
# which moves the box; see scenes/generated/baxter/box/ for valid ones.
name: baxter_box
include: box.yaml
base_offset: {position: [0.3, -0.2, -0.95], orientation: [0, 0, 0.707, -0.707]}
