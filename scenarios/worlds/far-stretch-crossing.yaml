# Root cause 5 (docs/controller.md): the M-line passed a band's tip without a hit; far
# round the obstacle, the follower, keeping more than its nominal distance on the tip,
# crossed that stretch 57 deg behind H and took it for the return to H: unreachable.
# Now only a crossing within 5 hit_return_window_deg behind H counts: reached.
# (Generated: skinsim worlds generate --seed 2 --first 62 --count 1.)
name: "far-stretch-crossing"
world:
  obstacles:
    - {name: "o0", shape: "polygon", x_m: 0.3613, y_m: -0.5196, angle_deg: 119.86,
       points_m: [0.0504, 0.0184, -0.0067, 0.0446, -0.054, -0.0095, -0.0315, -0.0369, 0.0542, -0.0087], depth_m: 0.5, albedo: 0.8}
host:
  start_theta1_deg: 59
  start_theta2_deg: -108
  targets:
    - {theta1_deg: -78, theta2_deg: -119}
expect:
  leg_results: ["reached"]
  min_clearance_m: 0
sim:
  max_time: 400
