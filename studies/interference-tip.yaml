# Interference inside the joint limits (docs/interference.md): the wrist-tip fan of module 4
# (f0 11.4 kHz) lights the forearm's lower face, module 3 (f0 10.8 kHz), at elbow angles
# around -60 deg (found by the bench's pair search; about 0.1x the lock threshold).
# The reference df of this module pair is 11.4 - 10.8 = 0.6 kHz.
#   skinsim study studies/interference-tip.yaml -o /tmp/interference-tip
# 20 cases of about 0.3 s of CPU each.
study:
  name: interference-tip
  kind: interference
  base_scenario: ../scenarios/reference.yaml
  fidelity: circuit
parameters:
  - key: interference.victim_module
    values: [3]
  - key: interference.aggressor_module
    values: [4]
  - key: interference.victim_signal.source
    values: [target]
  - key: interference.theta2_deg
    values: [-70, -65, -60, -55, -50]
  - key: interference.df_hz
    values: [0, 600, 1200, 2400]
plots:
  - {type: line, x: interference.df_hz, y: error_counts_max, series: interference.theta2_deg}
  - {type: map, x: interference.theta2_deg, y: interference.df_hz, z: error_counts_max}
