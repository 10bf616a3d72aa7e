# worlds-ci's 30 generated worlds (seed 1) with Kp = 25 deg/V and with the PUMA controller
# in another servo phase (its 36 ms command cycle starting 18 ms later), each combination
# with the reference Kp = 10 and phase 0 too (issue 15: the same verdicts expected).
#   skinsim study studies/worlds-variants.yaml -o /tmp/worlds-variants -j 2
study:
  name: worlds-variants
  kind: worlds
  base_scenario: ../scenarios/reference.yaml
  seed: 1
worlds:
  seed: 1
  count: 30
  obstacles: 1..4
parameters:
  - {key: host.leg_timeout, values: [300 s]}
  - {key: controller.planner.kp_deg_per_v, values: [10, 25]}
  - {key: computers.puma.phase, values: [0 s, 18 ms]}
