# Fig. 13: three obstacles touching link 1 (Type I), link 2 (Type II) and the wrist
# (Type III) at once as the straight arm turns up. With local direction "left" the step
# planner must choose the move that crosses no other contact's tangent (towards A: along
# the wrist obstacle's tangent), never touching any of them. planner.csv shows it: at the
# first step with three contacts (t = 0.366 s) the chosen tangent is the wrist's Type III
# one, (-0.26, 0.97); the golden planner trace pins this choice.
# The target (40, 0) lies inside the upper-arm obstacle's C-space image (theta1 from about
# 18 to 59 deg for every theta2), so the honest outcome is "unreachable": DPP follows the
# boundary up the forearm obstacle's image, turns where that image and the upper-arm
# obstacle's come within the sensing range of each other (near (-26, 110) deg: the merged
# boundary is followed, the pocket behind is not entered), goes round the joint limits and
# comes up along the upper-arm obstacle's image back to its hit point H (5.5, 0) deg with no
# leave point (Bug2). The loop is long (about 12.7 rad of C-space path), so the leg needs
# about 37 s; leg_timeout leaves room for it. On the closing stretch (theta2 from -133 up to
# 0 deg) two upper-arm pairs see the same face (twins, step_planner.h); they count as one
# surface, so the follower closes in to the following distance and meets H. (Before, each
# twin vetoed the other's approach rotation, the follower stayed at Vs = 4.1 V, passed
# 9.5 deg wide of H and circled until the timeout.)
name: "multi-contact"
description: "Fig. 13: Type I, II and III contacts at once; (0,0) -> (40,0)"
world:
  obstacles:
    - {name: "on-link1", shape: "cylinder", x_m: 0.2196, y_m: 0.1774, radius_m: 0.025, depth_m: 0.5}
    - {name: "on-link2", shape: "cylinder", x_m: 0.5698, y_m: 0.2622, radius_m: 0.025, depth_m: 0.5}
    - {name: "at-wrist", shape: "cylinder", x_m: 0.8843, y_m: 0.2900, radius_m: 0.025, depth_m: 0.5}
host:
  start_theta1_deg: 0
  start_theta2_deg: 0
  targets:
    - {theta1_deg: 40, theta2_deg: 0}
  allow_target_in_obstacle: true   # the target lies inside the C-space obstacle on purpose
  leg_timeout: 60
expect:
  leg_results: ["unreachable"]
  min_clearance_m: 0
sim:
  max_time: 90
