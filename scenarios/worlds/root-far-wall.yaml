# Lever look-ahead (docs/controller.md, cause 13): the only way to T passes between the
# band's lower tip (o0's image) and a cylinder beside J1 (o1), which the upper arm's root
# keeps at 76-82 mm all along the theta2 = -135 deg limit. Following the limit, the
# follower saw the cylinder through a pair near J1 at Vs within the 0.75 V look-ahead and
# took the passage for closed; it went round the free region back to H: "back at the hit
# point with no leave point" (30.3 s) for a reachable target. A pair so near J1 moves
# 1.7 mm per degree: that wall was 10-20 deg away in C-space. The look-ahead now scales
# with the pair's lever below veto_lever_ref_m (0.5 m): reached at 38.8 s.
# (Generated: skinsim worlds generate --seed 7 --first 72 --count 1.)
name: "root-far-wall"
description: "generated world: seed 7, index 72, expected reached"
world:
  obstacles:
    - {name: "o0", shape: "box", x_m: 0.2605, y_m: -0.6782, angle_deg: 0, size_x_m: 0.0881, size_y_m: 0.2752, depth_m: 0.5, albedo: 0.8}
    - {name: "o1", shape: "cylinder", x_m: 0.0492, y_m: 0.2857, radius_m: 0.134, depth_m: 0.5, albedo: 0.8}
host:
  start_theta1_deg: -105
  start_theta2_deg: -66
  targets:
    - {theta1_deg: -46, theta2_deg: 126}
expect:
  leg_results: ["reached"]
  min_clearance_m: 0
