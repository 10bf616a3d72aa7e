# Check fault (skinsim check): module 4 (the tip fans) given module 3's VCO rate. Inside
# the joint limits (elbow near -62 deg) the wrist fan's light reaches the forearm's lower
# face: vco.rates-too-close (docs/interference.md, "Inside the joint limits").
name: "check-equal-vco-rates"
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
  modules:
    - {f0_hz: 9000}
    - {f0_hz: 9600}
    - {f0_hz: 10200}
    - {f0_hz: 10800}
    - {f0_hz: 10800}
