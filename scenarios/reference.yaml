# skinsim reference scenario: every key with the reference value of ../shared/spec/SYSTEM.md.
# Units are in the key names and in the trailing comments; durations are "36 ms", "1.6 ms",
# "5 us", "250 ns" or a number of seconds. See docs/scenarios.md for the format.
# A scenario file only needs the keys it changes; everything else takes these defaults.
# Regenerate after adding a key (tests/scenario checks this file is up to date):
#   (sed -n '/^# ---/q;p' scenarios/reference.yaml; echo '# ---';
#    echo '{}' | skinsim show-config /dev/stdin) > new.yaml && mv new.yaml scenarios/reference.yaml
# ---
name: "reference"                       # scenario name (documentation only)
description: ""                         # free text (documentation only)
arm:
  geometry:
    l1_m: 0.4318                        # [m] shoulder to elbow (DH a2)
    l2_m: 0.4323                        # [m] elbow to wrist centre
    wrist_offset_deg: 2.69              # [deg] elbow->wrist line off the forearm axis
    elbow_tail_m: 0.149                 # [m] forearm behind the elbow (extended elbow)
    upper_width_m: 0.15                 # [m] upper-arm width
    fore_width_m: 0.12                  # [m] forearm width
    theta1_min_deg: -110                # [deg] shoulder lower limit
    theta1_max_deg: 110                 # [deg] shoulder upper limit
    theta2_min_deg: -135                # [deg] elbow lower limit
    theta2_max_deg: 135                 # [deg] elbow upper limit
  dynamics:
    rotor_set: "corke1994"              # reflected rotor inertia set; one of corke1994 | armstrong1986
    m11_link_kgm2: 2.1097               # [kg m^2] M11 without rotor
    m22_link_kgm2: 0.36165              # [kg m^2] M22 without rotor
    m12_const_kgm2: 0.36178             # [kg m^2] constant part of M12
    m_cos_kgm2: 0.38612                 # [kg m^2] coefficient of cos(theta2)
    m_sin_kgm2: 0.010957                # [kg m^2] coefficient of sin(theta2)
    rotor1_kgm2: 2.325                  # [kg m^2] G^2 Jm, joint 1
    rotor2_kgm2: 0.577                  # [kg m^2] G^2 Jm, joint 2
    rotor1_armstrong_kgm2: 4.754        # [kg m^2] G^2 Jm, joint 1, rotor_set armstrong1986
    rotor2_armstrong_kgm2: 0.862        # [kg m^2] G^2 Jm, joint 2, rotor_set armstrong1986
    gravity_m_s2: 9.81                  # [m/s^2] gravity
    g1_cos_kgm: 3.7956                  # [kg m] gravity term a
    g1_sin_kgm: -0.1044                 # [kg m] gravity term b
    g12_cos_kgm: 0.89421                # [kg m] gravity term c
    g12_sin_kgm: 0.025375               # [kg m] gravity term d
    gear1: 107.815                      # gear ratio, joint 1
    gear2: 53.7063                      # gear ratio, joint 2
    viscous1_nms: 9.5                   # [N m s/rad] viscous friction, joint 1
    viscous2_nms: 3.98                  # [N m s/rad] viscous friction, joint 2
    coulomb1_pos_nm: 13.6               # [N m] Coulomb friction, joint 1, +
    coulomb1_neg_nm: 7.65               # [N m] Coulomb friction, joint 1, -
    coulomb2_pos_nm: 7.09               # [N m] Coulomb friction, joint 2, +
    coulomb2_neg_nm: 5.64               # [N m] Coulomb friction, joint 2, -
    coulomb_smoothing_rad_s: 0.005      # [rad/s] tanh smoothing width near zero velocity
    torque_constant_nm_a: 0.228         # [N m/A] motor side (documentation only)
    motor_torque_limit_nm: 0.9          # [N m] motor side, both joints
  servo:
    inner_rate_hz: 1000                 # [Hz] inner joint loop rate
    velocity_scale_deg_s: 0.25          # [deg/s] per command count (signed 8-bit)
    encoder_resolution_deg: 0.001       # [deg] joint encoder resolution
    kp1_nm_rad: 4000                    # [N m/rad] PD gain, joint 1
    kd1_nms_rad: 400                    # [N m s/rad] PD gain, joint 1
    kp2_nm_rad: 1500                    # [N m/rad] PD gain, joint 2
    kd2_nms_rad: 150                    # [N m s/rad] PD gain, joint 2
    gravity_compensation: true          # feed gravity torque forward
world:
  obstacles: []
  arm_albedo: 0.5                       # the links' surface reflectance
  arm_specular: false                   # the links' surface is mirror-like
hardware:
  layout:
    modules: 5                          # sensor modules (3-bit module select; the paper's layout and Senscon have 5)
    pairs_per_module: 16                # pairs per module (4-bit pair address; Senscon's sensor map has 16)
    beam_half_angle_deg: 15             # [deg] emitter and detector cone half angle
    standoff_m: 0                       # [m] sensor face above the link
    led_detector_gap_m: 0.006           # [m] LED to phototransistor spacing
    tip_fan_pairs: 8                    # module 4: pairs fanned round each link end
    tip_fan_span_deg: 180               # [deg] span of a fan
  optics:
    rays_per_beam: 48                   # rays sampled per beam
    beam_profile_sigma_deg: 7.5         # [deg] Gaussian LED profile off axis
    detector_half_angle_deg: 20         # [deg] acceptance half-angle of the phototransistor
    specular_tolerance_deg: 2           # [deg] a mirror returns light only this close to normal
    ambient_dc_a: 2e-06                 # [A] ambient photocurrent (DC)
    ambient_ripple_a: 4e-08             # [A] ambient ripple amplitude
    ambient_ripple_hz: 120              # [Hz] ambient ripple frequency
    calibration_albedo: 0.8             # calibration target reflectance
    calibration_size_in: 2              # [in] calibration square side
    detection_distance_in: 5            # [in] calibration square just detected here
    nominal_distance_in: 2.5            # [in] following distance (analog out 3 V)
    responsivity_a: 0                   # [A] photocurrent per unit collected light; 0 = calibrate
  receiver:
    is_a: 1e-14                         # [A] phototransistor saturation current
    beta_f: 500                         # forward current gain
    beta_r: 1                           # reverse current gain
    cje_f: 1e-11                        # [F] base-emitter junction capacitance
    cjc_f: 2e-11                        # [F] base-collector junction capacitance
    dark_current_a: 2e-08               # [A] dark current
    vcc_v: 5                            # [V] collector supply
    thermal_voltage_v: 0.025852         # [V] kT/q
    load_ohm: 1000                      # [ohm] emitter load resistor
    highpass_hz: 6400                   # [Hz] high-pass corner
    amp_gain: 20                        # receiver amplifier gain
    amp_pole_hz: 1e+06                  # [Hz] amplifier pole
    amp_rail_v: 5                       # [V] amplifier rails (+-)
    limiter_v: 0.3                      # [V] PLL input limiter V_L
    kv_per_v: 0.5                       # [1/V] VCO gain k_v
    vco_clamp: 0.14                     # VCO frequency clamp, fraction of f0
    pulse_width_s: 5e-06                # [s] one-shot pulse width
    led_current_a: 1                    # [A] LED pulse current
    gm_a_v: 6e-05                       # [A/V] detector transconductance
    r2_ohm: 3900                        # [ohm] loop filter R2 (pin 2)
    c2_f: 1.3e-08                       # [F] loop filter C2 (pin 2)
    r3_ohm: 4700                        # [ohm] output filter R3 (pin 1)
    c3_f: 2.6e-08                       # [F] output filter C3 (pin 1)
    out_corner_hz: 1600                 # [Hz] IC4 low-pass corner
    out_order: 2                        # IC4 low-pass order (1 or 2)
    out_gain: 0                         # IC4 gain; 0 = calibrate
    out_offset_v: 5                     # [V] IC4 offset
    out_min_v: 0                        # [V] analog out lower clamp
    out_max_v: 5                        # [V] analog out upper clamp
    lock_input_vrms: 0.02               # [V] PLL lock threshold at the limiter input (rms)
    v2_quiescent_v: 2.5                 # [V] quiescent level of pin 2 (loop filter)
    v1_quiescent_v: 2.5                 # [V] quiescent level of pin 1 (quadrature)
    nominal_photocurrent_a: 0           # [A] pulse photocurrent for calibrating out_gain; 0 = 4x the lock threshold
    calibration_ambient_a: 2e-06        # [A] ambient DC under which lock threshold and 3 V are defined
    digital_hysteresis: 0.1             # comparator hysteresis, fraction of threshold
    rel_tol: 1e-05                      # integrator relative tolerance
    abs_tol: 1e-07                      # integrator absolute tolerance
    circuit_solver: "rosenbrock"        # circuit fidelity's integrator (cvode: the reference, docs/receiver.md); one of rosenbrock | cvode
  modules:
    - f0_hz: 9000                       # [Hz] free-running VCO frequency
      phase0: 0                         # [cycles] initial VCO phase
    - f0_hz: 9600                       # [Hz] free-running VCO frequency
      phase0: 0                         # [cycles] initial VCO phase
    - f0_hz: 10200                      # [Hz] free-running VCO frequency
      phase0: 0                         # [cycles] initial VCO phase
    - f0_hz: 10800                      # [Hz] free-running VCO frequency
      phase0: 0                         # [cycles] initial VCO phase
    - f0_hz: 11400                      # [Hz] free-running VCO frequency
      phase0: 0                         # [cycles] initial VCO phase
  adc:
    bits: 8                             # ADC resolution
    vref_v: 5                           # [V] ADC full scale
    conversion_s: 1e-05                 # [s] conversion time
  costs:
    - op: "port_write"                  # operation name (used by timing.tasks operations)
      best_s: 2e-06                     # [s] best-case execution time
      worst_s: 3e-06                    # [s] worst-case execution time
    - op: "port_read"                   # operation name (used by timing.tasks operations)
      best_s: 2e-06                     # [s] best-case execution time
      worst_s: 3e-06                    # [s] worst-case execution time
    - op: "table_lookup"                # operation name (used by timing.tasks operations)
      best_s: 8e-06                     # [s] best-case execution time
      worst_s: 1.2e-05                  # [s] worst-case execution time
    - op: "tangent"                     # operation name (used by timing.tasks operations)
      best_s: 9e-05                     # [s] best-case execution time
      worst_s: 0.00014                  # [s] worst-case execution time
    - op: "shm_write"                   # operation name (used by timing.tasks operations)
      best_s: 3e-06                     # [s] best-case execution time
      worst_s: 5e-06                    # [s] worst-case execution time
    - op: "planner_step"                # operation name (used by timing.tasks operations)
      best_s: 6e-04                     # [s] best-case execution time
      worst_s: 0.0011                   # [s] worst-case execution time
controller:
  senscon:
    poll_order: "pair_major"            # order in which the 80 pairs are read; one of pair_major | module_major | custom
    custom_order: []                    # for custom: flattened (module, pair) pairs
    dwell_s: 0.00125                    # [s] a pair address is held this long
    calibration_code: []                # ADC codes of the calibration table; empty = measure it
    calibration_distance_m: []          # [m] distances of the calibration table
    detect_code_threshold: 0            # 0 = derive from the calibration (code at 5 in)
    detect_distance_m: 0.127            # [m] where the derived detection threshold sits
    adc_volts_per_code: 0.01953125      # [V] Vs = code * this (the ADC's LSB)
  planner:
    kp_deg_per_v: 10                    # [deg/V] Rot = Kp (3 - Vs)
    reference_v: 3                      # [V] analog out to follow at
    local_direction: "left"             # direction of contour following; one of left | right
    max_speed_deg_s: 20                 # [deg/s] joint speed of a step
    target_tolerance_deg: 0.5           # [deg] target counts as reached within this
    mline_tolerance_deg: 0.5            # [deg] how close to S-T counts as on the M-line
    hit_return_tolerance_deg: 1         # [deg] back at H means unreachable
    l1_m: 0.4318                        # [m] assumed shoulder to elbow
    l2_m: 0.4323                        # [m] assumed elbow to wrist
    elbow_tail_m: 0.149                 # [m] assumed elbow tail
    theta1_min_deg: -110                # [deg] assumed limit
    theta1_max_deg: 110                 # [deg] assumed limit
    theta2_min_deg: -135                # [deg] assumed limit
    theta2_max_deg: 135                 # [deg] assumed limit
    torus: false                        # joints unlimited: C-space is a torus
    velocity_scale_deg_s: 0.25          # [deg/s] joint velocity per command-byte count
    max_rotation_deg: 90                # [deg] |Rot| is clipped to this
    crossing_tolerance: 0.02            # move . N above this crosses a tangent
    stop_radius_deg: 2                  # [deg] speed ramps down linearly inside this of T
    limit_sense_deg: 4                  # [deg] a joint limit is sensed within this
    limit_follow_deg: 2                 # [deg] joint limits are followed at this distance
    lost_contact_turn_rate: 15          # [rad/rad] heading turn per rad travelled without contact
    max_record_age_s: 0.1               # [s] older shared-memory records are ignored
    target_capture_deg: 5               # [deg] following within this of T with the way free: leave for T
    veto_lookahead_v: 0.75              # [V] a crossed contact vetoes when Vs - reference is within this times d . N
    veto_min_rate: 0.25                 # a contact beyond the reference vetoes only moves with d . N at least this
    veto_lever_ref_m: 0.5               # [m] link-1 contacts with a smaller lever (m/rad) get the look-ahead times lever / this; 0 = off
    follow_continuity_deg: 90           # [deg] contacts within this of the last followed normal are tried first
    hit_return_window_deg: 3            # [deg] returns to H count after 4 of these of path since H
    upper_width_m: 0.15                 # [m] assumed upper-arm width
    fore_width_m: 0.12                  # [m] assumed forearm width
    beam_half_angle_deg: 15             # [deg] assumed beam half angle (self view)
    self_view_range_m: 0.15             # [m] a beam meeting the arm's other link within this is ignored
computers:
  senscon:
    period: 0 s                         # activation period; 0 = free-running loop (the only one modelled)
    phase: 0 s                          # first activation after time zero
    drift_ppm: 0                        # [ppm] clock drift; 0 only (the loop is timed by hardware.costs)
  planner:
    period: 1.6 ms                      # activation period
    phase: 0 s                          # first activation after time zero
    drift_ppm: 0                        # [ppm] clock drift; + runs fast
  puma:
    period: 36 ms                       # activation period
    phase: 0 s                          # first activation after time zero
    drift_ppm: 0                        # [ppm] clock drift; + runs fast
host:
  start_theta1_deg: 0                   # [deg] start S
  start_theta2_deg: 0                   # [deg] start S
  targets: []
  leg_timeout: 120 s                    # give up a leg after this
  abort_at: 0 s                         # host abort time; 0 = never
  allow_target_in_obstacle: false       # a target pose may touch an obstacle (else a scenario error)
timing:
  tasks: []
  chains: []
  constraints: []
expect:
  leg_results: []                       # expected result per leg; empty = not checked; one of reached | unreachable | collision | aborted | timeout
  min_clearance_m: 0                    # [m] the run must stay strictly above this clearance
  min_clearance_fraction: 0.25          # minimum clearance >= this x the following distance; 0 = not checked
  max_follow_turn_deg_mean: 6           # [deg] each leg's mean turn of the commanded direction per cycle while following (legs of at least 50 cycles of following)
  max_lost_contacts: 15                 # losses of contact while following, per leg; -1 = not checked
  max_tracking_error: 0.5               # the arm's motion against the planner's commands over 10 command cycles, as a fraction of the commanded path, per leg; 0 = not checked
  timing_pass: true                     # timing verification must pass
sim:
  seed: 1                               # seed of every random stream
  max_time: 600 s                       # stop the run at this simulated time
  fidelity: "envelope"                  # receiver model fidelity of the run; one of circuit | envelope
  trace_signal_period: 36 ms            # sampling period of the signal traces
  cost_mode: "random"                   # execution time of each 68020 operation: best, worst, midpoint, or uniform random; one of best | worst | nominal | random
  watchdog_period: 1 ms                 # period of the host's true-geometry contact watchdog
  leg_settle: 72 ms                     # pause after a leg ends before the next target is sent
  event_trace: true                     # write the full event trace
  arm_rk4_substeps: 2                   # arm integrator: RK4 steps per servo interval; 0 = CVODE Adams (the reference)
  optics_reuse_below_m: 0.00015         # [m] re-evaluate a module's coupling at a servo tick once its pair moved this far; 0 = at every tick (the reference)
interference:
  victim_module: 0                      # module whose reading is hit
  victim_pair: -1                       # victim pair; -1 = auto (the pair the aggressor couples into most)
  aggressor_module: 2                   # module whose LED light reaches the victim
  aggressor_pair: -1                    # lit aggressor pair; -1 = auto (the pair that couples into the victim most)
  theta1_deg: 0                         # [deg] bench pose: shoulder
  theta2_deg: 153                       # [deg] bench pose: elbow; angle between the links = 180 - |theta2|; limits not enforced
  rates: "modules"                      # modules: both f0s from hardware.modules; df: the aggressor's = victim f0 + df_hz (chosen by giving df_hz); one of modules | df
  df_hz: 0                              # [Hz] with rates df: aggressor f0 minus victim f0 (overrides hardware.modules)
  aggressor_phase_cycles: 0             # [cycles] aggressor's initial VCO phase minus the victim's
  coupling: "optics"                    # foreign light from the optics at the pose, or foreign_photocurrent_a; one of optics | photocurrent
  coupling_scale: 1                     # multiplies the optical coupling (occlusion, what-if)
  foreign_photocurrent_a: 0             # [A] for coupling photocurrent: the foreign pulse photocurrent
  victim_signal:
    source: "none"                      # own signal: none, a square target on axis, the pose's own coupling, or a photocurrent; one of none | target | pose | photocurrent
    target_distance_in: 2.5             # [in] for target: distance on the pair's axis
    target_size_in: 2                   # [in] for target: square side
    target_albedo: 0.8                  # for target: reflectance
    photocurrent_a: 0                   # [A] for photocurrent: the own pulse photocurrent
  aggressor_signal:
    source: "none"                      # own signal: none, a square target on axis, the pose's own coupling, or a photocurrent; one of none | target | pose | photocurrent
    target_distance_in: 2.5             # [in] for target: distance on the pair's axis
    target_size_in: 2                   # [in] for target: square side
    target_albedo: 0.8                  # for target: reflectance
    photocurrent_a: 0                   # [A] for photocurrent: the own pulse photocurrent
  settle: 5 ms                          # first sample instant
  duration: 20 ms                       # end of the bench run (last sample)
  sample_period: 50 us                  # time between samples
faults: []
