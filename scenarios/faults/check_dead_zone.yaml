# Check fault (skinsim check): the tip fans span 40 deg instead of 180 deg, leaving the
# link ends' corners in no beam: coverage.dead-zone (a 102 mm dead zone at the 2.5 in
# following distance, wider than the 2 in calibration square).
name: "check-dead-zone"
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
hardware:
  layout:
    tip_fan_span_deg: 40
