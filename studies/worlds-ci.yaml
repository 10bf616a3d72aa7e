# Planning on worlds nobody tuned it to, CI size (docs/worlds.md, docs/studies.md kind
# worlds): 30 generated worlds (seed 1, 1-4 obstacles), each labelled reached or
# unreachable by the C-space oracle, run through the full co-simulation (envelope receivers)
# and tallied: correct, wrong verdict, timeout, contact, path against Bug2's bound.
# The legs get 300 s: about twice what the longest Bug2 bound of such sets (~45 rad) takes
# at the planner's top speed (20 deg/s). Failures are drawn into DIR/gallery/.
#   skinsim study studies/worlds-ci.yaml -o /tmp/worlds-ci -j 2
# The same worlds as files: skinsim worlds generate --seed 1 --count 30 -o DIR
study:
  name: worlds-ci
  kind: worlds
  base_scenario: ../scenarios/reference.yaml
  seed: 1
worlds:
  seed: 1
  count: 30
  obstacles: 1..4
parameters:
  - {key: host.leg_timeout, values: [300 s]}
