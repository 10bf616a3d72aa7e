# The reference module-interference study (SYSTEM.md section 11, docs/interference.md).
# Victim: module 0 (upper arm, upper face, f0 9.0 kHz); aggressor: module 2 (forearm,
# upper face), its f0 set to the victim's + df. The pairs that face each other are found
# from the layout and the optics at each elbow angle (interference.*_pair = -1, auto); with
# the reference 15 deg LED cone and 20 deg detector cone the side faces see each other only
# for theta2 in about 150..156 deg (beyond the 135 deg joint limit; the bench does not
# enforce limits). The victim reads a 2x2 in target at 2.5 in, white (3 V, the nominal
# following distance: interference shows as missed detections) or black (0.05, below
# detection: interference shows as false detections). Receiver value swept: IC4's corner.
#   skinsim study studies/interference.yaml -o /tmp/interference
# 864 cases of about 0.3 s of CPU each (circuit fidelity, 20 ms of bench time, 3 runs).
study:
  name: interference
  kind: interference
  base_scenario: ../scenarios/reference.yaml
  fidelity: circuit
parameters:
  - key: interference.victim_signal.source
    values: [target]
  - key: interference.victim_signal.target_albedo
    values: [0.8, 0.05]
  - key: hardware.receiver.out_corner_hz
    values: [800, 1600, 3200]
  - key: interference.theta2_deg
    values: [149, 150, 151, 152, 153, 154, 155, 156]
  - key: interference.df_hz
    values: [0, 10, 25, 50, 100, 150, 200, 300, 400, 600, 800, 1000, 1200, 1600, 2000, 2400, 3000, 4000]
plots:
  - {type: line, x: interference.df_hz, y: error_counts_max, series: interference.theta2_deg}
  - {type: map, x: interference.theta2_deg, y: interference.df_hz, z: error_counts_max}
  - {type: line, x: interference.df_hz, y: error_counts_max, series: hardware.receiver.out_corner_hz}
  - {type: line, x: interference.df_hz, y: false_detections, series: interference.victim_signal.target_albedo}
  - {type: line, x: interference.df_hz, y: missed_detections, series: interference.victim_signal.target_albedo}
  - {type: line, x: interference.df_hz, y: vco_pull_hz, series: interference.theta2_deg}
