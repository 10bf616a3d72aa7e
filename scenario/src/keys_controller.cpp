// Scenario keys of the software on the two 68020 boards (controller/controller_params.h).
#include <cmath>
#include <string>

#include "interval_check.h"
#include "skinsim/controller/sensor_site.h"
#include "skinsim/scenario/keys.h"
#include "text_util.h"

namespace skinsim::controller {
using scenario::ParamVisitor;
using scenario::Range;
using scenario::detail::check_less;
using scenario::detail::format_number;

namespace {
// A cone half angle: [0.1, 90) deg (hardware_models::kMinConeHalfAngleDeg).
const Range kCone{hardware_models::kMinConeHalfAngleDeg, 90.0, false, true};
// The largest ADC code (hardware.adc.bits is at most hardware_models::kMaxAdcBits).
constexpr double kMaxAdcCode = (1 << hardware_models::kMaxAdcBits) - 1;

// A given calibration table as controller::RangeCalibration takes it: codes and distances
// strictly increasing, the detection threshold (given, or derived at detect_distance_m) on
// the table.
void check_calibration_table(ParamVisitor& v, const SensconParams& p) {
  const auto& codes = p.calibration_code;
  const auto& distances = p.calibration_distance_m;
  if (codes.empty()) return;  // measured at run time
  for (const auto& [key, list] :
       {std::pair{"calibration_code", &codes}, std::pair{"calibration_distance_m", &distances}})
    for (std::size_t i = 1; i < list->size(); ++i)
      if (!((*list)[i] > (*list)[i - 1])) {
        v.error(key, std::string("expected strictly increasing entries, got ") +
                         format_number((*list)[i]) + " after " + format_number((*list)[i - 1]));
        return;
      }
  if (p.detect_code_threshold > 0 && p.detect_code_threshold < codes.front())
    v.error("detect_code_threshold", "expected at least the table's first code (" +
                                         format_number(codes.front()) + "), got " +
                                         std::to_string(p.detect_code_threshold));
  if (p.detect_code_threshold == 0 && p.detect_distance_m < distances.front())
    v.error("detect_distance_m", "expected at least the table's first distance (" +
                                     format_number(distances.front()) + " m), got " +
                                     format_number(p.detect_distance_m));
}
}  // namespace

// Senscon's poll loop and its ADC-code-to-distance table.
void visit(ParamVisitor& v, SensconParams& p) {
  v.choice("poll_order", p.poll_order, kPollOrderNames, "order in which the 80 pairs are read");
  v.numbers("custom_order", p.custom_order, Range::closed(0, 15), std::nullopt, "",
            "for custom: flattened (module, pair) pairs");
  v.number("dwell_s", p.dwell_s, Range::closed(1e-6, 1), "s", "a pair address is held this long");
  v.numbers("calibration_code", p.calibration_code, Range::closed(0, kMaxAdcCode), std::nullopt, "",
            "ADC codes of the calibration table; empty = measure it");
  v.numbers("calibration_distance_m", p.calibration_distance_m, Range::closed(0, 100), std::nullopt,
            "m", "distances of the calibration table");
  v.integer("detect_code_threshold", p.detect_code_threshold, Range::closed(0, kMaxAdcCode),
            "0 = derive from the calibration (code at 5 in)");
  v.number("detect_distance_m", p.detect_distance_m, {0.0, 100.0, true, false}, "m",
           "where the derived detection threshold sits");
  v.number("adc_volts_per_code", p.adc_volts_per_code, {0.0, 1000.0, true, false}, "V",
           "Vs = code * this (the ADC's LSB)");
  if (!v.reading()) return;
  if (p.poll_order == PollOrder::kCustom &&
      (p.custom_order.empty() || p.custom_order.size() % 2 != 0))
    v.error("custom_order",
            "expected a non-empty list of (module, pair) pairs when poll_order is "
            "custom, got " +
                std::to_string(p.custom_order.size()) + " numbers");
  for (std::size_t i = 0; i < p.custom_order.size(); ++i) {
    const double x = p.custom_order[i];
    if (x != std::floor(x)) {
      v.error("custom_order", "expected whole numbers, got " + format_number(x));
      break;
    }
    // Even positions name a module of the layout (Senscon polls modules 0..4).
    if (i % 2 == 0 && x >= kModules) {
      v.error("custom_order", "expected module numbers 0.." + std::to_string(kModules - 1) +
                                  " at even positions, got " + format_number(x));
      break;
    }
  }
  if (p.calibration_code.size() != p.calibration_distance_m.size()) {
    v.error("calibration_distance_m", "expected as many entries as calibration_code (" +
                                          std::to_string(p.calibration_code.size()) + "), got " +
                                          std::to_string(p.calibration_distance_m.size()));
    return;
  }
  check_calibration_table(v, p);
}

// The step planner and DPP, with the arm dimensions the controller assumes.
void visit(ParamVisitor& v, PlannerParams& p) {
  v.number("kp_deg_per_v", p.kp_deg_per_v, {0.0, 1e4, true, false}, "deg/V", "Rot = Kp (3 - Vs)");
  v.number("reference_v", p.reference_v, Range::closed(0, 5), "V", "analog out to follow at");
  v.choice("local_direction", p.local_direction, kLocalDirectionNames,
           "direction of contour following");
  v.number("max_speed_deg_s", p.max_speed_deg_s, {0.0, 1e4, true, false}, "deg/s",
           "joint speed of a step");
  v.number("target_tolerance_deg", p.target_tolerance_deg, {0.0, 360.0, true, false}, "deg",
           "target counts as reached within this");
  v.number("mline_tolerance_deg", p.mline_tolerance_deg, {0.0, 360.0, true, false}, "deg",
           "how close to S-T counts as on the M-line");
  v.number("hit_return_tolerance_deg", p.hit_return_tolerance_deg, {0.0, 360.0, true, false}, "deg",
           "back at H means unreachable");
  v.number("l1_m", p.l1_m, {0.0, 10.0, true, false}, "m", "assumed shoulder to elbow");
  v.number("l2_m", p.l2_m, {0.0, 10.0, true, false}, "m", "assumed elbow to wrist");
  v.number("elbow_tail_m", p.elbow_tail_m, Range::closed(0, 10), "m", "assumed elbow tail");
  v.number("theta1_min_deg", p.theta1_min_deg, Range::closed(-360, 360), "deg", "assumed limit");
  v.number("theta1_max_deg", p.theta1_max_deg, Range::closed(-360, 360), "deg", "assumed limit");
  v.number("theta2_min_deg", p.theta2_min_deg, Range::closed(-360, 360), "deg", "assumed limit");
  v.number("theta2_max_deg", p.theta2_max_deg, Range::closed(-360, 360), "deg", "assumed limit");
  v.boolean("torus", p.torus, "joints unlimited: C-space is a torus");
  v.number("velocity_scale_deg_s", p.velocity_scale_deg_s, {0.0, 10.0, true, false}, "deg/s",
           "joint velocity per command-byte count");
  v.number("max_rotation_deg", p.max_rotation_deg, Range::closed(0, 180), "deg",
           "|Rot| is clipped to this");
  v.number("crossing_tolerance", p.crossing_tolerance, Range::closed(0, 10), "",
           "move . N above this crosses a tangent");
  v.number("stop_radius_deg", p.stop_radius_deg, {0.0, 360.0, true, false}, "deg",
           "speed ramps down linearly inside this of T");
  v.number("limit_sense_deg", p.limit_sense_deg, Range::closed(0, 360), "deg",
           "a joint limit is sensed within this");
  v.number("limit_follow_deg", p.limit_follow_deg, {0.0, 360.0, true, false}, "deg",
           "joint limits are followed at this distance");
  v.number("lost_contact_turn_rate", p.lost_contact_turn_rate, Range::closed(0, 1e4), "rad/rad",
           "heading turn per rad travelled without contact");
  v.number("max_record_age_s", p.max_record_age_s, {0.0, 1e4, true, false}, "s",
           "older shared-memory records are ignored");
  v.number("target_capture_deg", p.target_capture_deg, Range::closed(0, 360), "deg",
           "following within this of T with the way free: leave for T");
  v.number("veto_lookahead_v", p.veto_lookahead_v, Range::closed(0, 1e9), "V",
           "a crossed contact vetoes when Vs - reference is within this times d . N");
  v.number("veto_min_rate", p.veto_min_rate, Range::closed(0, 1), "",
           "a contact beyond the reference vetoes only moves with d . N at least this");
  v.number("veto_lever_ref_m", p.veto_lever_ref_m, Range::closed(0, 100), "m",
           "link-1 contacts with a smaller lever (m/rad) get the look-ahead times lever / this; 0 "
           "= off");
  v.number("follow_continuity_deg", p.follow_continuity_deg, Range::closed(0, 180), "deg",
           "contacts within this of the last followed normal are tried first");
  v.number("hit_return_window_deg", p.hit_return_window_deg, {0.0, 360.0, true, false}, "deg",
           "returns to H count after 4 of these of path since H");
  v.number("upper_width_m", p.upper_width_m, {0.0, 10.0, true, false}, "m",
           "assumed upper-arm width");
  v.number("fore_width_m", p.fore_width_m, {0.0, 10.0, true, false}, "m", "assumed forearm width");
  v.number("beam_half_angle_deg", p.beam_half_angle_deg, kCone, "deg",
           "assumed beam half angle (self view)");
  v.number("self_view_range_m", p.self_view_range_m, {0.0, 10.0, true, false}, "m",
           "a beam meeting the arm's other link within this is ignored");
  if (!v.reading()) return;
  check_less(v, "theta1_min_deg", p.theta1_min_deg, "theta1_max_deg", p.theta1_max_deg);
  if (!p.torus && !(p.limit_sense_deg > p.limit_follow_deg))
    v.error("limit_sense_deg", "expected more than limit_follow_deg (" +
                                   format_number(p.limit_follow_deg) + "), got " +
                                   format_number(p.limit_sense_deg));
  check_less(v, "theta2_min_deg", p.theta2_min_deg, "theta2_max_deg", p.theta2_max_deg);
}

void visit(ParamVisitor& v, ControllerParams& p) {
  v.section("senscon", [&] { visit(v, p.senscon); });
  v.section("planner", [&] { visit(v, p.planner); });
}

}  // namespace skinsim::controller
