# The shelf scene where Baxter stands for it in MotionBenchMaker (reference/scenes.md).
name: baxter_shelf
include: shelf.yaml
base_offset: {position: [0.4, 0, -0.7]}
