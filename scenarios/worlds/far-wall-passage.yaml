# Veto look-ahead (docs/controller.md, step planner): from H the follower went up the
# theta1 = 110 deg limit and left along the theta2 = 135 deg limit, turned down at the
# corner with a far wall (a cylinder seen by the upper arm's pairs, Vs 4 V), closing in by
# Rot's 10 deg; the next obstacle's top came within the 1 V look-ahead before the follower
# reached the reference, so it turned along that top back to H and missed the 6 deg passage
# between the two: unreachable at 4.5 s for a reachable target. With the 0.75 V look-ahead
# it passes: reached at 17.4 s.
# (Generated: skinsim worlds generate --seed 4 --first 72 --count 1.)
name: "far-wall-passage"
description: "generated world: seed 4, index 72, expected reached"
world:
  obstacles:
    - {name: "o0", shape: "cylinder", x_m: 0.353, y_m: 0.6034, radius_m: 0.0157, depth_m: 0.5, albedo: 0.8}
    - {name: "o1", shape: "box", x_m: 0.2889, y_m: 0.0657, angle_deg: 254.84, size_x_m: 0.266, size_y_m: 0.1711, depth_m: 0.5, albedo: 0.8}
    - {name: "o2", shape: "box", x_m: -0.4843, y_m: 0.2906, angle_deg: 55.08, size_x_m: 0.2633, size_y_m: 0.0443, depth_m: 0.5, albedo: 0.8}
host:
  start_theta1_deg: 105
  start_theta2_deg: 123
  targets:
    - {theta1_deg: 105, theta2_deg: -34}
expect:
  leg_results: ["reached"]
  min_clearance_m: 0
