# The first 20 of worlds-ci's generated worlds at circuit fidelity (the receivers
# integrated at circuit level instead of the envelope tables; issue 15: the same verdicts
# as at envelope fidelity expected). About 1.5x real time per case.
#   skinsim study studies/worlds-circuit.yaml -o /tmp/worlds-circuit -j 2
study:
  name: worlds-circuit
  kind: worlds
  base_scenario: ../scenarios/reference.yaml
  fidelity: circuit
  seed: 1
worlds:
  seed: 1
  count: 20
  obstacles: 1..4
parameters:
  - {key: host.leg_timeout, values: [300 s]}
