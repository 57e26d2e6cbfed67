# The table scene where Baxter stands for it in MotionBenchMaker (reference/scenes.md).
name: baxter_table
include: table.yaml
base_offset: {position: [0.15, 0, -0.4]}
