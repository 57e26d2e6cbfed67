robot: panda
samples: 2000
seed: 0
counts:
  adjacent: 9
  always: 1
  never: 0
allowed_collisions:
- - panda_hand
  - panda_leftfinger
- - panda_hand
  - panda_rightfinger
- - panda_link0
  - panda_link1
- - panda_link1
  - panda_link2
- - panda_link2
  - panda_link3
- - panda_link3
  - panda_link4
- - panda_link4
  - panda_link5
- - panda_link5
  - panda_link6
- - panda_link6
  - panda_link7
- - panda_hand
  - panda_link7
