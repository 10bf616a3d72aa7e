# Root cause 15 (docs/controller.md): round the whole boundary from H (a region closed by
# a band near J1 and an obstacle on the theta2 = -135 deg limit), the loop came back onto
# the M-line 5.8 deg beyond H with the way to T free there (the follower keeps a little
# more than its distance in the concave corner), left, and met the same surface again
# 0.6 deg later: a new hit, and a second loop of the same boundary (83.7 s, 29.1 rad, 1.126
# of Bug2's bound). Now that re-hit is the return to H: unreachable at 44.6 s (15.5 rad).
# max_time 60 s fails the old behaviour (its leg would still be following).
# (Generated: skinsim worlds generate --seed 11 --first 13 --count 1.)
name: "grazing-leave"
description: "generated world: seed 11, index 13, expected unreachable"
world:
  obstacles:
    - {name: "o0", shape: "polygon", x_m: 0.1321, y_m: -0.2343, angle_deg: 141.38,
       points_m: [0.0417, 0.0106, 0.0224, 0.0212, -0.0306, 0.0182, -0.0461, 0.0026, -0.0373, -0.0144, 0.0233, -0.0209, 0.0403, -0.012], depth_m: 0.5, albedo: 0.8}
    - {name: "o1", shape: "cylinder", x_m: 0.7788, y_m: 0.3273, radius_m: 0.0502, depth_m: 0.5, albedo: 0.8}
host:
  start_theta1_deg: 103
  start_theta2_deg: -109
  targets:
    - {theta1_deg: -108, theta2_deg: -116}
expect:
  leg_results: ["unreachable"]
  min_clearance_m: 0
sim:
  max_time: 60 s
