# Check fault (skinsim check): a custom poll table that reads modules 0-3 pair-major and
# never module 4 (the tip fans). The poll is a fifth shorter, so every timing constraint
# passes; the consistency check poll.unpolled-pair finds module 4's 16 pairs.
name: "check-unpolled-module"
world:
  obstacles:
    - name: "box"
      shape: "box"
      x_m: 0.6
      y_m: 0.25
      size_x_m: 0.2
      size_y_m: 0.1
host:
  targets:
    - theta1_deg: 40
      theta2_deg: 0
sim:
  max_time: 2 s
controller:
  senscon:
    poll_order: "custom"
    custom_order: [
      0, 0, 1, 0, 2, 0, 3, 0,
      0, 1, 1, 1, 2, 1, 3, 1,
      0, 2, 1, 2, 2, 2, 3, 2,
      0, 3, 1, 3, 2, 3, 3, 3,
      0, 4, 1, 4, 2, 4, 3, 4,
      0, 5, 1, 5, 2, 5, 3, 5,
      0, 6, 1, 6, 2, 6, 3, 6,
      0, 7, 1, 7, 2, 7, 3, 7,
      0, 8, 1, 8, 2, 8, 3, 8,
      0, 9, 1, 9, 2, 9, 3, 9,
      0, 10, 1, 10, 2, 10, 3, 10,
      0, 11, 1, 11, 2, 11, 3, 11,
      0, 12, 1, 12, 2, 12, 3, 12,
      0, 13, 1, 13, 2, 13, 3, 13,
      0, 14, 1, 14, 2, 14, 3, 14,
      0, 15, 1, 15, 2, 15, 3, 15
    ]
