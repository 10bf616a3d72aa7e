# Two modules that see one obstacle (docs/interference.md, "In the co-simulation"): the
# elbow bent to 120 deg and a white 50 mm box in its crook, 25 mm above the upper arm's
# upper face (module 0, 9.0 kHz) and 22 mm from the forearm (module 2's upper face, 10.2 kHz).
# Pair 9 of each lights the box; one bounce carries module 2's light into module 0's
# detector at 2.3 times the lock threshold (and module 0's into module 2's at 1.1 times).
# Senscon polls pair 9 of both modules only and the arm is held (a target it cannot
# approach at 1e-6 deg/s per count, rotating away from the box), so the receivers' inputs stay as they are: the
# interference bench's situation inside a run, at sim.fidelity circuit.
name: "shared-obstacle"
world:
  obstacles:
    - name: "box"
      shape: "box"
      x_m: 0.225
      y_m: 0.125
      size_x_m: 0.05
      size_y_m: 0.05
arm:
  servo:
    velocity_scale_deg_s: 1e-6
controller:
  senscon:
    poll_order: custom
    custom_order: [0, 9, 2, 9]
host:
  start_theta1_deg: 0
  start_theta2_deg: 120
  targets:
    - theta1_deg: -40
      theta2_deg: 120
sim:
  fidelity: circuit
  max_time: 40 ms
