# Module interference against the strength of the foreign light (docs/interference.md):
# the facing pose of studies/interference.yaml (theta2 = 153 deg, victim module 0 pair 3,
# aggressor module 2 pair 13, direct view, 181x the victim's lock threshold) with the
# optical coupling scaled down (occlusion, a less direct view) to 1e-4 of it, against the
# frequency difference. The victim reads a white 2x2 in target at 2.5 in (3 V).
#   skinsim study studies/interference-strength.yaml -o /tmp/interference-strength
# 144 cases of about 0.3 s of CPU each.
study:
  name: interference-strength
  kind: interference
  base_scenario: ../scenarios/reference.yaml
  fidelity: circuit
parameters:
  - key: interference.victim_signal.source
    values: [target]
  - key: interference.theta2_deg
    values: [153]
  - key: interference.coupling_scale
    values: [1, 0.1, 0.03, 0.01, 0.003, 0.001, 0.0003, 0.0001]
  - key: interference.df_hz
    values: [0, 10, 25, 50, 100, 150, 200, 300, 400, 600, 800, 1000, 1200, 1600, 2000, 2400, 3000, 4000]
plots:
  - {type: line, x: interference.df_hz, y: error_counts_max, series: interference.coupling_scale}
  - {type: map, x: interference.coupling_scale, y: interference.df_hz, z: error_counts_max}
  - {type: line, x: interference.df_hz, y: error_counts_mean, series: interference.coupling_scale}
  - {type: line, x: interference.df_hz, y: vco_pull_hz, series: interference.coupling_scale}
