# Root cause 1 (docs/controller.md): the Vs-regulated follower closes its loop round the
# obstacle image 5-9 deg behind the hit point H. Until session 6 "back at H" needed the
# M-line crossing within 3 deg behind H: the follower passed H and went round again until
# the leg timeout. Now any crossing of the stretch behind H counts: unreachable, in finite
# time. (A random world; the band cuts the C-space from limit to limit, T is beyond it.)
name: "return-behind-h"
world:
  obstacles:
    - name: "o0"
      shape: "cylinder"
      x_m: 0.4014
      y_m: 0.1154
      radius_m: 0.1084
host:
  start_theta1_deg: 82
  start_theta2_deg: 61
  targets:
    - {theta1_deg: -62, theta2_deg: -83}
expect:
  leg_results: ["unreachable"]
  min_clearance_m: 0
sim:
  max_time: 200
