# Fault campaign (issue 16 part 4; docs/verification.md, "Fault campaigns"): the paper's
# rectangle experiment with each hardware fault and each parameter mutation alone, every
# case through the timing analysis, the timing monitors of its run and the run verdict,
# classified against the fault-free run (case 0).
#   build/apps/skinsim study studies/faults-campaign.yaml -o out/faults-campaign -j 2
# The pairs faulted are those that see the box most (modules 2 and 3, pairs 10-15: the
# forearm's faces near the wrist; pair 46 = module 2 pair 14 is the one nearest the
# fault-free run's closest approach) and the tip pair with the closest readings (module 4
# pair 8); the planner and servo windows fall while the arm follows the box on leg 0
# (1.7 s - 9.1 s).
study:
  name: faults-campaign
  kind: faults
  base_scenario: ../scenarios/paper/rectangle.yaml
parameters:
  # A run the fault keeps from its targets ends at 60 s (twice the fault-free run's 29.9 s),
  # a leg at 40 s (twice the longer fault-free leg), not at the scenario's 240 s and 120 s:
  # the same verdict (a leg timeout) in a quarter of the simulation.
  - {key: sim.max_time, values: [60 s]}
  - {key: host.leg_timeout, values: [40 s]}
faults:
  - {kind: dead_led, module: 3, pair: 12}
  - {kind: dead_led, module: 2, pair: 12}
  - {kind: dead_detector, module: 3, pair: 11}
  - {kind: dead_detector, module: 2, pair: 13}
  - {kind: dead_led, module: 2, pair: 14}
  - {kind: dead_led, module: 4, pair: 8}
  - {kind: degraded_led, module: 3, pair: 12, factor: 0.7}
  - {kind: degraded_led, module: 3, pair: 12, factor: 0.4}
  - {kind: degraded_led, module: 3, pair: 12, factor: 0.1}
  - {kind: degraded_led, module: 2, pair: 12, factor: 0.3}
  - {kind: degraded_led, module: 2, pair: 14, factor: 0.3}
  - {kind: adc_bit_stuck, bit: 7, value: 1}
  - {kind: adc_bit_stuck, bit: 7, value: 0}
  - {kind: adc_bit_stuck, bit: 6, value: 1}
  - {kind: adc_bit_stuck, bit: 5, value: 0}
  - {kind: adc_bit_stuck, bit: 0, value: 1}
  - {kind: adc_bit_flip, bit: 7}
  - {kind: adc_bit_flip, bit: 4}
  - {kind: adc_bit_flip, bit: 0}
  - {kind: planner_step_skipped, from: 4 s, until: 4.05 s}
  - {kind: planner_step_skipped, from: 4 s, until: 4.5 s}
  - {kind: planner_step_skipped, from: 4 s, until: 6 s}
  - {kind: planner_step_late, delay: 0.3 ms}
  - {kind: planner_step_late, delay: 1 ms}
  - {kind: planner_step_late, delay: 20 ms, from: 4 s, until: 8 s}
  - {kind: servo_command_dropped, from: 4 s, until: 4.5 s}
  - {kind: servo_command_dropped, from: 4 s, until: 8 s}
  - {kind: servo_command_duplicated, from: 4 s, until: 5 s}
  - {kind: servo_command_duplicated}
  - {kind: detector_blinded, module: 3, pair: 12, ambient_a: 1e-5}
  - {kind: detector_blinded, module: 3, pair: 12, ambient_a: 1e-4}
  - {kind: detector_blinded, module: 3, pair: 12, ambient_a: 1e-3}
  - {kind: detector_blinded, module: 2, pair: 14, ambient_a: 1e-4, ripple_a: 1e-5, from: 4 s, until: 8 s}
  - {kind: select_bit_stuck, bit: 0, value: 1}
  - {kind: select_bit_stuck, bit: 3, value: 0}
  - {kind: select_bit_stuck, bit: 4, value: 1}
  - {kind: select_bit_stuck, bit: 6, value: 1, from: 4 s, until: 6 s}
  - {kind: select_bit_stuck, bit: 7, value: 0, from: 4 s, until: 4.5 s}
  - {kind: clock_drift, computer: planner, drift_ppm: 1000}
  - {kind: clock_drift, computer: planner, drift_ppm: -100000, from: 4 s, until: 8 s}
  - {kind: clock_drift, computer: puma, drift_ppm: 10000}
  - {kind: clock_drift, computer: puma, drift_ppm: -100000, from: 4 s, until: 8 s}
  - {kind: vco_drift, module: 3, offset_hz: 300, from: 4 s, until: 20 s}
  - {kind: vco_drift, module: 3, offset_hz: 550, from: 4 s, until: 20 s}
  - {kind: vco_drift, module: 0, offset_hz: -2000}
  - {kind: module_reset, module: 3, from: 4 s, until: 4.1 s}
  - {kind: module_reset, module: 3, from: 4 s, until: 8 s}
  - {kind: module_reset, module: 2}
  - {kind: module_reset, module: 4, from: 4 s, until: 6 s}
mutations:
  - "controller.senscon.dwell_s=0.0025"
  - "controller.senscon.dwell_s=0.0001"
  - "computers.planner.period=3 ms"
  - "computers.puma.period=72 ms"
  # The seeded misses of issue 16 part 1 (docs/timing.md, "Limits and the safety budget"):
  # the PUMA at 60 ms, the planner at 40 ms, Senscon's threshold at the code of 2 in.
  - "computers.puma.period=60 ms"
  - "computers.planner.period=40 ms"
  - "controller.senscon.detect_code_threshold=123"
  - "controller.planner.max_speed_deg_s=40"
  - "controller.planner.reference_v=2"
  - "controller.planner.reference_v=4"
  - "controller.planner.kp_deg_per_v=40"
  - "controller.planner.max_record_age_s=0.01"
  - "controller.senscon.detect_distance_m=0.05"
  - "controller.senscon.adc_volts_per_code=0.025"
  - "hardware.adc.vref_v=4"
  - "hardware.adc.vref_v=6"
  - "arm.servo.velocity_scale_deg_s=0.5"
  - "arm.servo.velocity_scale_deg_s=0.125"
  - "hardware.costs[5].worst_s=0.0018"
  # Design mutations thought of after the checks were built (docs/verification.md, "Fresh
  # design mutations"): receiver, optics, servo and layout changes.
  - "hardware.receiver.highpass_hz=640"
  - "hardware.optics.ambient_ripple_a=2e-7"
  - "hardware.receiver.out_corner_hz=100"
  - "hardware.optics.detector_half_angle_deg=5"
  - "hardware.layout.standoff_m=0.03"
  - "arm.servo.kd1_nms_rad=0"
  - "arm.servo.inner_rate_hz=100"
  - "arm.dynamics.motor_torque_limit_nm=0.1"
  - "faults=[{kind: dead_led, module: 3, pair: 0}, {kind: dead_led, module: 3, pair: 1}, {kind: dead_led, module: 3, pair: 2}, {kind: dead_led, module: 3, pair: 3}, {kind: dead_led, module: 3, pair: 4}, {kind: dead_led, module: 3, pair: 5}, {kind: dead_led, module: 3, pair: 6}, {kind: dead_led, module: 3, pair: 7}, {kind: dead_led, module: 3, pair: 8}, {kind: dead_led, module: 3, pair: 9}, {kind: dead_led, module: 3, pair: 10}, {kind: dead_led, module: 3, pair: 11}, {kind: dead_led, module: 3, pair: 12}, {kind: dead_led, module: 3, pair: 13}, {kind: dead_led, module: 3, pair: 14}, {kind: dead_led, module: 3, pair: 15}]"
