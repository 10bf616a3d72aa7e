# A small phase sweep for timing verification (SYSTEM.md section 9/10): the three
# computers are asynchronous, so their relative phases are swept. Each case co-simulates
# the paper's rectangle scenario for 0.2 s (the approach, before any contact) and
# reports the planner overruns, the longest full poll and the ADC sample errors.
#   skinsim study studies/examples/phase-sweep.yaml -o /tmp/phase-sweep
# 8 cases; about 2-4 s of CPU each on the reference machine (docs/studies.md).
study:
  name: phase-sweep
  kind: run
  base_scenario: ../../scenarios/paper/rectangle.yaml
  fidelity: envelope
parameters:
  - key: sim.max_time            # one value: a fixed override of the base scenario
    values: [0.2 s]
  - key: computers.planner.phase
    values: [0 s, 0.4 ms, 0.8 ms, 1.2 ms]
  - key: computers.puma.phase
    values: [0 s, 18 ms]
plots:
  - {type: line, x: computers.planner.phase, y: max_poll_time_s, series: computers.puma.phase}
  - {type: line, x: computers.planner.phase, y: max_error_counts, series: computers.puma.phase}
  - {type: map, x: computers.planner.phase, y: computers.puma.phase, z: planner_overruns}
