# The box scene where Baxter stands for it in MotionBenchMaker (reference/scenes.md).
name: baxter_box
include: box.yaml
base_offset: {position: [0.3, -0.2, -0.95], orientation: [0, 0, 0.707, -0.707]}
