# Root cause 10 (docs/controller.md): round the whole boundary (a band merged with the
# theta2 limits), the follower came back up past H 3.6 deg on the obstacle's side: outside
# the return tolerance and the +-2 deg gate, and not behind H. It went on, closed on its own
# path, turned back and went round the other way: unreachable only at 87.5 s. Now on the
# first loop round, after a path of 4 pi windows, an M-line crossing up to 2 windows (6 deg)
# beyond H also counts as the return: unreachable at 45 s (sim.max_time 60 s makes the old
# way fail).
# (Generated: skinsim worlds generate --seed 2 --first 132 --count 1.)
name: "return-beside-h"
world:
  obstacles:
    - {name: "o0", shape: "polygon", x_m: 0.145, y_m: 0.3366, angle_deg: 0.64,
       points_m: [0.0467, 0.0412, -0.0609, 0.0234, -0.0358, -0.0488, 0.0545, -0.0333], depth_m: 0.5, albedo: 0.8}
host:
  start_theta1_deg: -83
  start_theta2_deg: -48
  targets:
    - {theta1_deg: 103, theta2_deg: -9}
expect:
  leg_results: ["unreachable"]
  min_clearance_m: 0
sim:
  max_time: 60
