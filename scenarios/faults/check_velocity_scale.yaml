# Check fault (skinsim check): the servo moves 0.5 deg/s per command count while the
# planner sizes its bytes for 0.25: the arm moves twice as fast as planned
# (planner.velocity-scale-mismatch).
name: "check-velocity-scale"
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
arm:
  servo:
    velocity_scale_deg_s: 0.5
