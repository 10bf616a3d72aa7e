name: rich
description: "obstacles, targets, tasks: \"quoted\" and a tab\t"
world:
  obstacles:
    - {name: box1, shape: box, x_m: 0.55, y_m: 0.3, size_x_m: 0.1, size_y_m: 0.25, albedo: 0.8}
    - {name: post, shape: cylinder, x_m: -0.4, y_m: 0.5, radius_m: 0.03, specular: true}
    - name: "C"
      shape: polygon
      x_m: -0.6
      y_m: -0.9
      points_m: [0, 0, 0.3, 0, 0.3, 0.1, 0.1, 0.1, 0.1, 0.3, 0, 0.3]
      albedo: 0.05
host:
  start_theta1_deg: 0
  start_theta2_deg: 0
  targets:
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0, kp_deg_per_v: 25}
hardware:
  modules:
    - {f0_hz: 9000.5, phase0: 0.25}
    - {f0_hz: 9600}
    - {f0_hz: 10200}
    - {f0_hz: 10800}
    - {f0_hz: 11400, phase0: 0.1}
timing:
  tasks:
    - name: poll
      resource: senscon
      activation: loop
      operations: [port_write*80, port_read*80, table_lookup*80, tangent*80, shm_write*80]
      writes: [sensor_data]
    - name: step
      resource: planner
      period: 1.6 ms
      offset: 250 ns
      operations: [planner_step]
      reads: [sensor_data, arm_position]
      writes: [command]
    - {name: servo, resource: puma, period: 36 ms, reads: [command], writes: [arm_position]}
  chains:
    - {name: reaction, steps: [poll, step, servo]}
  constraints:
    - {name: step_deadline, kind: deadline, target: step, bound: 1.6 ms}
    - {name: react, kind: reaction, target: reaction, bound: 100 ms}
    - {name: settle, kind: settling, target: adc, counts: 1}
expect:
  leg_results: [reached, reached]
  min_clearance_m: 0.01
sim:
  seed: 18446744073709551
  max_time: 0.02 s
