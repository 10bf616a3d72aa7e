# World check (skinsim check): the obstacle of seed 2's generated world-0220, a triangle
# whose 31.8 deg apex touched the forearm's lower face between two beams (docs/
# controller.md, cause 9): no pair of a row reads such a corner at the following distance
# before it reaches the skin: world.sharp-corner, for both links (the upper arm's rows
# protect corners from about 54 deg, the forearm's from about 61 deg).
name: "check-sharp-corner"
world:
  obstacles:
    - {name: "o0", shape: "polygon", x_m: 0.6632, y_m: -0.3416, angle_deg: 249.84,
       points_m: [0.0293, 0.0172, -0.044, -0.0048, -0.0058, -0.0225], depth_m: 0.5, albedo: 0.8}
host:
  start_theta1_deg: -59
  start_theta2_deg: -22
  targets:
    - {theta1_deg: 97, theta2_deg: -61}
sim:
  max_time: 2 s
