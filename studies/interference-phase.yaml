# Equal rates (docs/interference.md): victim and aggressor at the same f0 and both reading
# the same white target at 2.5 in, so both VCOs are pulled alike and the rates are truly
# equal; the aggressor's phase offset is swept over a cycle for three strengths of the
# facing pair's light (theta2 = 153 deg, coupling scaled).
#   skinsim study studies/interference-phase.yaml -o /tmp/interference-phase
# 24 cases of about 0.3 s of CPU each.
study:
  name: interference-phase
  kind: interference
  base_scenario: ../scenarios/reference.yaml
  fidelity: circuit
parameters:
  - key: interference.victim_signal.source
    values: [target]
  - key: interference.aggressor_signal.source
    values: [target]
  - key: interference.df_hz
    values: [0]
  - key: interference.coupling_scale
    values: [0.01, 0.001, 0.0001]
  - key: interference.aggressor_phase_cycles
    values: [0, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875]
plots:
  - {type: line, x: interference.aggressor_phase_cycles, y: error_counts_mean, series: interference.coupling_scale}
  - {type: line, x: interference.aggressor_phase_cycles, y: vco_pull_hz, series: interference.coupling_scale}
