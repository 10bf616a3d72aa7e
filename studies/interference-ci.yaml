# The module-interference study at CI size (docs/interference.md): two modules whose side
# faces look into each other (upper arm upper face, module 0 = victim; forearm upper face,
# module 2 = aggressor) at a facing elbow angle and a non-facing one, the aggressor's
# frequency equal to the victim's, close to it and 1.2 kHz / 3 kHz away; the victim reads a
# white target at 2.5 in and the coupling is scaled to 1 % (about twice the lock
# threshold) so the beat is not saturated. Run by tests/apps/interference_study_check.sh:
#   skinsim study studies/interference-ci.yaml -o /tmp/interference-ci
# 8 cases of about 0.2 s of CPU each.
study:
  name: interference-ci
  kind: interference
  base_scenario: ../scenarios/reference.yaml
  fidelity: circuit
parameters:
  - key: interference.victim_signal.source
    values: [target]
  - key: interference.coupling_scale
    values: [0.01]
  - key: interference.settle
    values: [3 ms]
  - key: interference.duration
    values: [10 ms]
  - key: interference.theta2_deg
    values: [150, 153]
  - key: interference.df_hz
    values: [0, 100, 1200, 3000]
plots:
  - {type: line, x: interference.df_hz, y: error_counts_max, series: interference.theta2_deg}
  - {type: map, x: interference.theta2_deg, y: interference.df_hz, z: error_counts_max}
