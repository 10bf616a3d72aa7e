# The planner's torus mode (controller.planner.torus, SYSTEM.md section 7: "The
# configuration space is a torus, or a rectangle of it where joints are limited"), run
# through the whole co-simulation. The target's shoulder angle, -130 deg, lies beyond the
# PUMA's -110 deg limit; on the torus it is 120 deg away across the +-180 deg seam (the
# other way round, through 0, is 240 deg), and a box behind the arm blocks that arc: the
# arm hits it at theta1 = 148 deg, follows its C-space image over the seam, leaves and
# reaches the target's lift at theta1 = 230 deg. The planner's positions are unwrapped, so
# the arm's own joints must allow them: arm.geometry limits at the widest the keys take
# (+-360 deg, one turn each way; the servo holds its reference at these limits).
name: "torus-wrap"
arm:
  geometry: {theta1_min_deg: -360, theta1_max_deg: 360, theta2_min_deg: -360, theta2_max_deg: 360}
world:
  obstacles:
    - {name: "block", shape: "box", x_m: -0.75, y_m: 0.05, size_x_m: 0.1, size_y_m: 0.1}
controller:
  planner:
    torus: true
host:
  start_theta1_deg: 110
  start_theta2_deg: 30
  targets:
    - {theta1_deg: -130, theta2_deg: 30}
expect:
  leg_results: ["reached"]
  min_clearance_m: 0.02
sim:
  max_time: 100
