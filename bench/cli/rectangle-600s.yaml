# The rectangle run 20 times there and back (40 legs, about 600 s simulated): the memory
# and speed of long runs (bench/cli/time_run.sh -s, docs/performance.md issue 17).
# The paper's rectangle experiment (Fig. 15, Fig. 16a): one rectangular obstacle in the
# path; move (0 deg, 0 deg) -> (70 deg, 70 deg), then back to (0, 0), Kp = 10 deg/V.
# Expected: target reached both ways, the two contour pieces together outline the
# obstacle's C-space image, no contact.
name: "rectangle"
description: "Fig. 15/16a: rectangular obstacle, (0,0) -> (70,70) -> (0,0), Kp = 10 deg/V"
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
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0}
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0}
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0}
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0}
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0}
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0}
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0}
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0}
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0}
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0}
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0}
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0}
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0}
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0}
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0}
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0}
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0}
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0}
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0}
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0}
expect:
  leg_results: []
  min_clearance_m: 0
sim:
  max_time: 600
