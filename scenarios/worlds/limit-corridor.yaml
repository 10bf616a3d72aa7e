# Root cause 4 (docs/controller.md): a passage between an obstacle image and the joint
# limit theta1 = 110 deg, wider than the following distance. A far surface seen at a slant
# vetoed every move along the limit (the Fig. 13 rule with any sensed contact), the
# follower turned back at the passage and closed its loop behind H: unreachable. Now a
# contact vetoes only when its margin to the reference is within veto_lookahead_v times
# the crossing rate, and the nearest contact's tangent is tried first: reached.
# (Generated: skinsim worlds generate --seed 1 --first 28 --count 1.)
name: "limit-corridor"
world:
  obstacles:
    - {name: "o0", shape: "cylinder", x_m: 0.0127, y_m: -0.4495, radius_m: 0.0654, depth_m: 0.5, albedo: 0.8}
    - {name: "o1", shape: "polygon", x_m: 0.4635, y_m: -0.0271, angle_deg: 181.62,
       points_m: [0.1427, 0.0709, -0.1222, 0.0912, -0.0653, -0.1217, 0.0836, -0.1147], depth_m: 0.5, albedo: 0.8}
    - {name: "o2", shape: "box", x_m: 0.1413, y_m: 0.4604, angle_deg: 0, size_x_m: 0.0414, size_y_m: 0.3342, depth_m: 0.5, albedo: 0.8}
host:
  start_theta1_deg: 102
  start_theta2_deg: -21
  targets:
    - {theta1_deg: 104, theta2_deg: 131}
expect:
  leg_results: ["reached"]
  min_clearance_m: 0
sim:
  max_time: 400
