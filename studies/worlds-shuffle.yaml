# worlds-ci's 30 generated worlds with --shuffle: each case's co-simulation permutes its
# simultaneous events of equal priority with the case's seed (issue 15: the same verdicts
# as without expected).
#   skinsim study studies/worlds-shuffle.yaml -o /tmp/worlds-shuffle -j 2
study:
  name: worlds-shuffle
  kind: worlds
  base_scenario: ../scenarios/reference.yaml
  seed: 1
  shuffle: true
worlds:
  seed: 1
  count: 30
  obstacles: 1..4
parameters:
  - {key: host.leg_timeout, values: [300 s]}
