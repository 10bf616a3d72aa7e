# A target inside the C-space image of the rectangle obstacle: DPP follows the whole
# contour, comes back to its hit point without a leave point, and reports the target
# unreachable in finite time, without contact.
name: "unreachable"
description: "Target (31, 18) deg inside the rectangle's C-space obstacle"
world:
  obstacles:
    - name: "box"
      shape: "box"
      x_m: 0.50
      y_m: 0.58
      size_x_m: 0.14
      size_y_m: 0.14
      depth_m: 0.5
      albedo: 0.8
host:
  start_theta1_deg: 0
  start_theta2_deg: 0
  targets:
    - {theta1_deg: 31, theta2_deg: 18}
  allow_target_in_obstacle: true   # the target lies inside the C-space obstacle on purpose
expect:
  leg_results: ["unreachable"]
  min_clearance_m: 0
sim:
  max_time: 240
