# Root cause 2 (docs/controller.md): the follower, keeping more than its nominal distance,
# passes 3.4 deg beside T, past the end of the M-line, without crossing it, and came back to
# H: "unreachable" for a reachable target. Now passing within target_capture_deg of T,
# closer than H, with the way free, leaves for T: reached.
name: "passing-t"
world:
  obstacles:
    - name: "o0"
      shape: "box"
      x_m: 0.4356
      y_m: -0.3839
      size_x_m: 0.1089
      size_y_m: 0.0895
    - name: "o1"
      shape: "box"
      x_m: -0.3144
      y_m: 0.9230
      size_x_m: 0.2262
      size_y_m: 0.2088
      angle_deg: 52.1920
    - name: "o2"
      shape: "box"
      x_m: 0.3735
      y_m: -0.8865
      size_x_m: 0.1244
      size_y_m: 0.0918
      angle_deg: 25.7989
host:
  start_theta1_deg: -58
  start_theta2_deg: -39
  targets:
    - {theta1_deg: -71, theta2_deg: -114}
expect:
  leg_results: ["reached"]
  min_clearance_m: 0
sim:
  max_time: 200
