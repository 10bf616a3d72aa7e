# Check fault (skinsim check): the planner's drawings give a 0.425 m upper arm and a 0.10 m
# forearm width while the arm has 0.4318 m and 0.12 m: planner.geometry-mismatch (twice).
name: "check-planner-geometry"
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
controller:
  planner:
    l1_m: 0.425
    fore_width_m: 0.10
