# box class, instance 16 for baxter: made by `hyperplan problems generate` (seed 0, attempt 461); see manifest.yaml
name: box-baxter-0016
base_offset:
  position: [0.289493, -0.221276, -0.940742]
  orientation: [0.0, 0.0, -0.807366, 0.590051]
objects:
  - {name: Can1, cylinder: {radius: 0.03, length: 0.14}, position: [0.8, -0.164278, 0.55], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: base, box: [0.7, 0.7, 0.04], position: [0.8, 0.0, 0.44], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_left, box: [0.7, 0.04, 0.7], position: [0.8, -0.35, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_right, box: [0.7, 0.04, 0.7], position: [0.8, 0.35, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_front, box: [0.04, 0.7, 0.6], position: [0.45, 0.0, 0.7], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_back, box: [0.04, 0.7, 0.7], position: [1.15, 0.0, 0.8], orientation: [0.0, 0.0, 0.0, 1.0]}
  - {name: side_cap, box: [0.7, 0.7, 0.04], position: [0.9, 0.0, 1.35], orientation: [0.0, 0.382911, 0.0, 0.923785]}
