# Slant veto (docs/controller.md, cause 12): going round the band (o3's image) the long way,
# the follower came down the left obstacle's edge past the band's top, whose surface it saw
# at a slant (d . N about 0.2) at Vs a little above the reference; within the look-ahead,
# that far surface vetoed the move along the followed edge, so the follower switched to the
# band's top, closed a loop round it and, turned back, declared "both ways closed" for a
# reachable target (56.7 s). A contact beyond the reference now vetoes only moves heading
# into it at d . N >= veto_min_rate (0.25): reached at 49.6 s.
# (Generated: skinsim worlds generate --seed 2 --first 263 --count 1.)
name: "slant-veto-far-wall"
description: "generated world: seed 2, index 263, expected reached"
world:
  obstacles:
    - {name: "o0", shape: "cylinder", x_m: -0.0349, y_m: -0.365, radius_m: 0.0323, depth_m: 0.5, albedo: 0.8}
    - {name: "o1", shape: "box", x_m: -0.2567, y_m: 0.4249, angle_deg: 215.86, size_x_m: 0.0359, size_y_m: 0.0624, depth_m: 0.5, albedo: 0.8}
    - {name: "o2", shape: "polygon", x_m: 0.753, y_m: -0.0241, angle_deg: 216.08,
       points_m: [0.119, 0.059, 0.0312, 0.1234, -0.1026, 0.082, -0.1182, -0.0605, 0.0135, -0.1262, 0.1308, -0.0296], depth_m: 0.5, albedo: 0.8}
    - {name: "o3", shape: "polygon", x_m: 0.0451, y_m: 0.4483, angle_deg: 32.42,
       points_m: [-0.1184, -0.1689, 0.1184, -0.1689, 0.1184, 0.1689, 0.0655, 0.1689, 0.0655, -0.116, -0.0655, -0.116, -0.0655, 0.1689, -0.1184, 0.1689], depth_m: 0.5, albedo: 0.8}
host:
  start_theta1_deg: -34
  start_theta2_deg: 12
  targets:
    - {theta1_deg: 25, theta2_deg: -100}
expect:
  leg_results: ["reached"]
  min_clearance_m: 0
