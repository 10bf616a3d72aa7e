# Random fault campaign (issue 16 part 4; docs/verification.md, "Random faults"): faults
# drawn by a seeded generator (sweep/src/fault_generator.cpp: kind, target, size and window
# from the ranges the scenario's fault keys accept), not chosen by hand, on the same base as
# studies/faults-campaign.yaml. It checks that the campaign's score is not the hand-picked
# examples' alone.
#   build/apps/skinsim study studies/faults-random.yaml -o out/faults-random -j 2
study:
  name: faults-random
  kind: faults
  base_scenario: ../scenarios/paper/rectangle.yaml
parameters:
  - {key: sim.max_time, values: [60 s]}
  - {key: host.leg_timeout, values: [40 s]}
random_faults:
  seed: 16
  count: 40
  from_max: 20 s     # the fault-free run reaches its second target at 29.9 s
  length_max: 10 s
