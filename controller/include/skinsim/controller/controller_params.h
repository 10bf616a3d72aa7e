// Parameters of the software on the two 68020 boards (SYSTEM.md section 7). The controller
// knows the arm's nominal dimensions as its engineers would, not the simulator's model.
#pragma once

#include <string>
#include <vector>

#include "skinsim/core/names.h"

namespace skinsim::controller {

// The order in which Senscon polls the 80 pairs.
enum class PollOrder { kPairMajor, kModuleMajor, kCustom };
inline constexpr NameTable<PollOrder, 3> kPollOrderNames{{{"pair_major", PollOrder::kPairMajor},
                                                          {"module_major", PollOrder::kModuleMajor},
                                                          {"custom", PollOrder::kCustom}}};
// The side on which DPP keeps an obstacle it follows.
enum class LocalDirection { kLeft, kRight };
inline constexpr NameTable<LocalDirection, 2> kLocalDirectionNames{
    {{"left", LocalDirection::kLeft}, {"right", LocalDirection::kRight}}};

struct SensconParams {
  PollOrder poll_order = PollOrder::kPairMajor;
  std::vector<double> custom_order;  // flattened (module, pair) for "custom"
  double dwell_s = 1.25e-3;          // a pair address is held this long before reading
  // ADC code -> distance calibration table (white paper, on axis); empty = measure it.
  std::vector<double> calibration_code;
  std::vector<double> calibration_distance_m;
  int detect_code_threshold = 0;  // 0 = derive from the calibration (code at 5 in)
  // Added by the controller (issue 5):
  double detect_distance_m = 0.127;         // 5 in: where the derived threshold sits
  double adc_volts_per_code = 5.0 / 256.0;  // Vs = code * this (the ADC's LSB)
};

struct PlannerParams {
  double kp_deg_per_v = 10.0;  // Rot = Kp (3 - Vs)
  double reference_v = 3.0;
  LocalDirection local_direction = LocalDirection::kLeft;
  double max_speed_deg_s = 20.0;  // joint-space speed of a step
  double target_tolerance_deg = 0.5;
  double mline_tolerance_deg = 0.5;       // how close to S-T counts as on the M-line
  double hit_return_tolerance_deg = 1.0;  // back at H means unreachable
  // Arm dimensions the controller assumes (nominal drawings).
  double l1_m = 0.4318, l2_m = 0.4323, elbow_tail_m = 0.149;
  double theta1_min_deg = -110.0, theta1_max_deg = 110.0;
  double theta2_min_deg = -135.0, theta2_max_deg = 135.0;
  bool torus = false;  // joints unlimited: C-space is a torus
  // Added by the controller (issue 5):
  double velocity_scale_deg_s = 0.25;    // joint velocity per command-byte count
  double max_rotation_deg = 90.0;        // |Rot| is clipped to this
  double crossing_tolerance = 0.02;      // move . N > this "crosses" a tangent (unitless)
  double stop_radius_deg = 2.0;          // speed ramps down linearly inside this of T
  double limit_sense_deg = 4.0;          // a joint limit is "sensed" within this
  double limit_follow_deg = 2.0;         // ... and followed at this distance (Vs = reference)
  double lost_contact_turn_rate = 15.0;  // heading turn (rad) per rad travelled, no contact
  double max_record_age_s = 0.1;         // older shared-memory records are ignored
  double target_capture_deg = 5.0;       // following within this of T, with the way free: go to T
  // A sensed contact vetoes a move that crosses its tangent only when its margin beyond
  // the reference, Vs - reference_v, is within veto_lookahead_v times the crossing rate
  // d . N (a far surface met at a slant is not yet in the way). 1e9: every crossing vetoes.
  double veto_lookahead_v = 0.75;
  // The look-ahead is for a surface met head on (a concave corner ahead): a contact beyond
  // the following distance (Vs > reference_v) vetoes only a move that heads into it at
  // d . N >= veto_min_rate. A wall passed at a slant (a passage's far wall, narrowing towards
  // its mouth) comes near slowly; Rot keeps the distance and it vetoes once at reference_v.
  double veto_min_rate = 0.25;
  // The look-ahead anticipates the time to reach the following distance, and a pair's
  // distance changes at its lever (m per rad of joint motion: |constraint row|, tangent.h)
  // times the C-space speed: near J1 a far wall 20 mm out is many degrees away. A link-1
  // contact (its lever s sin psi is the pair's own) below veto_lever_ref_m gets the
  // look-ahead times lever / ref: the same time to reach it as at the reference lever.
  // 0: the look-ahead is in volts only.
  double veto_lever_ref_m = 0.5;
  // Following goes on along the surface followed at the last step: contacts whose normal is
  // within follow_continuity_deg of its normal are tried first (0: off, nearest first only).
  double follow_continuity_deg = 90.0;
  double hit_return_window_deg = 3.0;  // returns to H count after 4 of these of path since H
  // Self view (Senscon): a pair whose beam meets the arm's own other link within
  // self_view_range_m at the reported pose is ignored (it sees the arm, not an obstacle).
  double upper_width_m = 0.15, fore_width_m = 0.12;  // link widths from the drawings
  double beam_half_angle_deg = 15.0;
  double self_view_range_m = 0.15;  // beyond the 5 in detection range
};

struct ControllerParams {
  SensconParams senscon;
  PlannerParams planner;
};

}  // namespace skinsim::controller
