# Root cause 3 (docs/controller.md): the follower enters a pocket between the offset
# region of an obstacle and the theta2 = -135 deg joint limit through a passage it can pass
# only one way at its following distance, and circles inside it. Now a loop that does not
# pass H turns the follower back: it retraces its way out, passes H and goes round the other
# side, where it meets the M-line closer to T and leaves: reached.
name: "pocket-turn-back"
world:
  obstacles:
    - name: "o0"
      shape: "box"
      x_m: 0.3305
      y_m: 0.6599
      size_x_m: 0.2856
      size_y_m: 0.1582
    - name: "o1"
      shape: "box"
      x_m: 0.6804
      y_m: 0.6218
      size_x_m: 0.1119
      size_y_m: 0.1932
host:
  start_theta1_deg: 96
  start_theta2_deg: 32
  targets:
    - {theta1_deg: -15, theta2_deg: -92}
expect:
  leg_results: ["reached"]
  min_clearance_m: 0
sim:
  max_time: 200
