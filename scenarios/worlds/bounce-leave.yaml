# Root cause 6 (docs/controller.md): Kp = 25 with the PUMA's 36 ms cycle 18 ms out of
# phase. Round an enclosure the follower met the M-line 0.5-1 deg closer to T than H with
# the wall just beyond the following distance ahead; the leave test asked only that no
# near contact block the way, so it left, hit again at once and went round again, 14
# times, until the leg timeout. Now no contact may veto the way to T: unreachable at 55 s.
# (Generated: skinsim worlds generate --seed 1 --first 18 --count 1.)
name: "bounce-leave"
world:
  obstacles:
    - {name: "o0", shape: "box", x_m: 0.1471, y_m: 0.3737, angle_deg: 29.56, size_x_m: 0.2926, size_y_m: 0.0739, depth_m: 0.5, albedo: 0.8}
    - {name: "o1", shape: "polygon", x_m: -0.4146, y_m: 0.2502, angle_deg: 173.64,
       points_m: [0.1003, 0.0916, 0.0114, 0.1184, -0.1539, 0.0259, -0.1282, -0.0691, 0.0115, -0.1184, 0.1274, -0.07], depth_m: 0.5, albedo: 0.8}
    - {name: "o2", shape: "polygon", x_m: 0.2634, y_m: -0.164, angle_deg: 203.32,
       points_m: [0.1354, 0.0575, -0.0665, 0.1098, -0.1532, 0.0077, -0.075, -0.1063, 0.0901, -0.0986], depth_m: 0.5, albedo: 0.8}
    - {name: "o3", shape: "polygon", x_m: 0.4771, y_m: -0.3618, angle_deg: 106.23,
       points_m: [-0.1376, -0.112, 0.1376, -0.112, 0.1376, -0.0616, -0.0872, -0.0616, -0.0872, 0.112, -0.1376, 0.112], depth_m: 0.5, albedo: 0.8}
host:
  start_theta1_deg: -96
  start_theta2_deg: -124
  targets:
    - {theta1_deg: 29, theta2_deg: -27}
expect:
  leg_results: ["unreachable"]
  min_clearance_m: 0
controller:
  planner:
    kp_deg_per_v: 25
computers:
  puma:
    phase: 18 ms
sim:
  max_time: 400
