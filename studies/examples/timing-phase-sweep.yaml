# Timing verification as a study (docs/timing.md, docs/studies.md): the three computers are
# asynchronous, so their relative phases are swept here on the study runner (threads, MPI,
# resume) instead of `skinsim timing`'s random draws. Each case is the analysis of the
# timing model plus one co-simulation of the motion scenario (an obstacle in the arm's
# way, so the reaction chain has sensing onsets) with the phases as given; per constraint:
# analytic bound, observed worst, limit, slack, verdict.
#   skinsim study studies/examples/timing-phase-sweep.yaml -o /tmp/timing-phase-sweep
# 12 cases of 1 s simulated.
study:
  name: timing-phase-sweep
  kind: timing
  base_scenario: ../../scenarios/faults/motion.yaml
  fidelity: envelope
parameters:
  - key: sim.max_time
    values: [1 s]
  - key: computers.planner.phase
    values: [0 s, 0.4 ms, 0.8 ms, 1.2 ms]
  - key: computers.puma.phase
    values: [0 s, 12 ms, 24 ms]
plots:
  - {type: line, x: computers.planner.phase, y: poll_within_servo_cycle.observed_s, series: computers.puma.phase}
  - {type: map, x: computers.planner.phase, y: computers.puma.phase, z: reaction_obstacle_to_motion.observed_s}
