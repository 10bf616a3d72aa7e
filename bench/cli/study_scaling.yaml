# Scaling of a study (issue 17 part 4; bench/cli/study_scaling.sh runs it): 48 whole runs
# of the paper's rectangle experiment (30.6 s simulated each, envelope fidelity), the
# computers' phases swept so that no two cases are the same run but all take about as
# long: the cases are the unit of parallel work, so equal cases measure the runner, not
# the case mix.
study:
  name: study-scaling
  kind: run
  base_scenario: ../../scenarios/paper/rectangle.yaml
  fidelity: envelope
parameters:
  - key: computers.planner.phase
    values: [0 s, 0.2 ms, 0.4 ms, 0.6 ms, 0.8 ms, 1.0 ms, 1.2 ms, 1.4 ms]
  - key: computers.puma.phase
    values: [0 s, 6 ms, 12 ms, 18 ms, 24 ms, 30 ms]
