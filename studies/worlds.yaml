# Planning on worlds nobody tuned it to, full size (docs/worlds.md, docs/studies.md kind
# worlds): 320 generated worlds (seed 2, 1-4 obstacles; a different set from worlds-ci's),
# labelled by the C-space oracle, run through the full co-simulation (envelope receivers)
# and tallied as in worlds-ci.yaml. Legs get 300 s (see there). About 320 x 1-3 s of CPU.
#   skinsim study studies/worlds.yaml -o /tmp/worlds -j 2
#   mpirun -n 4 skinsim study studies/worlds.yaml -o /tmp/worlds -j 2
study:
  name: worlds
  kind: worlds
  base_scenario: ../scenarios/reference.yaml
  seed: 2
worlds:
  seed: 2
  count: 320
  obstacles: 1..4
parameters:
  - {key: host.leg_timeout, values: [300 s]}
