# Root cause 8 (docs/controller.md): following a small obstacle round its convex corner,
# its pairs lost it while a far band (a Type I surface 23 deg away) stayed in view; the
# follower took the band's tangent, went up the wrong side and closed its loop at H:
# unreachable. Now the followed surface out of view with only other, far surfaces seen
# counts as lost: the follower turns round the corner as with no contact; reached.
# (Generated: skinsim worlds generate --seed 2 --first 165 --count 1.)
name: "lost-corner"
world:
  obstacles:
    - {name: "o0", shape: "polygon", x_m: -0.5212, y_m: -0.2121, angle_deg: 118.38,
       points_m: [0.0423, 0.0075, 0.0115, 0.0294, -0.0331, 0.0198, -0.0427, -0.0062, -0.0332, -0.0197, 0.001, -0.0304, 0.0368, -0.0163], depth_m: 0.5, albedo: 0.8}
    - {name: "o1", shape: "polygon", x_m: 0.2682, y_m: -0.1939, angle_deg: 260.17,
       points_m: [0.1277, 0.0253, -0.0127, 0.1036, -0.1307, 0.0124, -0.0228, -0.1025, 0.1002, -0.0675], depth_m: 0.5, albedo: 0.8}
    - {name: "o2", shape: "box", x_m: -0.1681, y_m: 0.2889, angle_deg: 281.2, size_x_m: 0.1704, size_y_m: 0.2814, depth_m: 0.5, albedo: 0.8}
    - {name: "o3", shape: "box", x_m: 0.3173, y_m: -0.1367, angle_deg: 0, size_x_m: 0.3256, size_y_m: 0.0404, depth_m: 0.5, albedo: 0.8}
host:
  start_theta1_deg: -97
  start_theta2_deg: -75
  targets:
    - {theta1_deg: -102, theta2_deg: -126}
expect:
  leg_results: ["reached"]
  min_clearance_m: 0
sim:
  max_time: 400
