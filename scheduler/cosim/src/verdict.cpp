// The run verdict with causes (verdict.h).
#include "skinsim/scheduler/verdict.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>

#include "skinsim/core/printf_format.h"
#include "skinsim/core/units.h"

namespace skinsim::scheduler {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double mm(double m) { return m * 1e3; }

std::string pair_name(const ClosestApproach& a) {
  return printf_format("pair %d (module %d pair %d)", a.pair, a.pair_module, a.pair_in_module);
}

// Whether the pair nearest the closest point failed to report it: nothing in shared memory,
// not sensing, or a distance more than half the following distance beyond the true one.
bool skin_misread(const ClosestApproach& a, double follow_m) {
  if (!a.pair_reported || !a.pair_sensing) return true;
  return a.pair_distance_m > a.pair_true_distance_m + 0.5 * follow_m;
}

// The component the closest approach points at: the planner when the pair nearest the
// point reported it (it had the reading and still came this close); else the skin: its
// layout when the point was in no beam, the pair when it was in the pair's beam.
std::string closest_component(const ClosestApproach& a, double follow_m) {
  if (a.pair < 0) return "watchdog";
  if (!skin_misread(a, follow_m)) return "planner";
  if (!a.in_beam) return "skin layout (dead zone near " + pair_name(a) + ")";
  return "skin " + pair_name(a);
}

// "(box 'b1', forearm; pair 46 (module 2 pair 14), whose beam held the point 5.1 mm away,
// reported 58.0 mm 0.012 s before; the planner was following, commanding 20.2 deg/s)".
std::string closest_details(const ClosestApproach& a) {
  std::string out = "(";
  out += a.obstacle.empty() ? "an obstacle" : "'" + a.obstacle + "'";
  if (!a.link.empty()) out += ", " + a.link;
  if (a.pair >= 0) {
    out += "; " + pair_name(a) +
           (a.in_beam ? printf_format(", whose beam held the point %.1f mm away,",
                                      mm(a.pair_true_distance_m))
                      : printf_format(", the nearest site (%.1f mm; the point was in no beam),",
                                      mm(a.pair_true_distance_m)));
    if (!a.pair_reported)
      out += " had reported nothing yet";
    else if (!a.pair_sensing)
      out += printf_format(" reported no obstacle %.3f s before", a.pair_record_age_s);
    else
      out += printf_format(" reported %.1f mm %.3f s before", mm(a.pair_distance_m),
                           a.pair_record_age_s);
  }
  out += printf_format("; the planner was %s, commanding %.1f deg/s",
                       a.planner_mode == "follow"           ? "following"
                       : a.planner_mode == "move_to_target" ? "moving to the target"
                                                            : a.planner_mode.c_str(),
                       a.command_deg_s);
  // The planner converts counts with its own velocity scale; the arm with the servo's.
  if (std::abs(a.command_planner_deg_s - a.command_deg_s) > 1e-9 * (1 + a.command_deg_s))
    out += printf_format(" (%.1f deg/s in the planner's model)", a.command_planner_deg_s);
  return out + ")";
}

std::string leg_name(const scenario::Scenario& s, std::size_t i) {
  const auto& t = s.host.targets[i];
  return printf_format("leg %zu (target %g, %g deg)", i, t.theta1_deg, t.theta2_deg);
}

}  // namespace

double following_distance_m(const scenario::Scenario& s) {
  return units::in_to_m(s.hardware.optics.nominal_distance_in);
}

RunVerdict judge_run(const scenario::Scenario& s, const CosimResult& r) {
  RunVerdict v;
  auto fail = [&](std::string property, std::string component, SimTime t, double value,
                  double limit, std::string unit, std::string text) {
    v.failures.push_back({std::move(property), std::move(component), t.seconds(), value, limit,
                          std::move(unit), std::move(text)});
  };
  const double follow_m = following_distance_m(s);
  const ClosestApproach& a = r.closest;
  const bool touched = r.contact_count > 0;
  // The contact first: the leg it ended fails at the same instant.
  if (touched)
    fail("contact", closest_component(a, follow_m), a.at, a.clearance_m, 0.0, "m",
         printf_format("the arm touched an obstacle at %.3f s ", a.at.seconds()) +
             closest_details(a));
  const auto& want = s.expect.leg_results;
  for (std::size_t i = 0; i < want.size(); ++i) {
    const LegResult* leg = i < r.legs.size() ? &r.legs[i] : nullptr;
    if (leg && leg->result == want[i]) continue;
    const scenario::LegOutcome got = leg ? leg->result : scenario::LegOutcome::kNone;
    // A contact is its own failure (above); the leg it ended says so.
    const std::string component =
        got == scenario::LegOutcome::kCollision ? "watchdog"
        : got == scenario::LegOutcome::kAborted && r.status.reason == RunStatus::kError
            ? r.status.component
            : "planner";
    const SimTime t = leg ? leg->end : r.sim_time;
    std::string text = leg_name(s, i) + ": expected " + scenario::to_string(want[i]) + ", got " +
                       (leg ? scenario::to_string(got) : std::string("not run"));
    if (leg)
      text += printf_format(" at %.3f s (%s); %d hit(s), %d leave(s), %d loss(es) of contact",
                            t.seconds(), leg->reason.c_str(), leg->hits, leg->leaves,
                            leg->lost_contacts);
    fail("leg_results", component, t, kNaN, kNaN, "", text);
  }
  if (!touched && !(r.min_clearance_m > s.expect.min_clearance_m))
    fail("min_clearance_m", closest_component(a, follow_m), a.at, r.min_clearance_m,
         s.expect.min_clearance_m, "m",
         printf_format("min clearance %.1f mm at %.3f s ", mm(r.min_clearance_m), a.at.seconds()) +
             closest_details(a) +
             printf_format(" is not above expect.min_clearance_m %.1f mm",
                           mm(s.expect.min_clearance_m)));
  const double fraction = s.expect.min_clearance_fraction;
  if (!touched && fraction > 0 && r.min_clearance_m < fraction * follow_m)
    fail("min_clearance_fraction", closest_component(a, follow_m), a.at, r.min_clearance_m,
         fraction * follow_m, "m",
         printf_format("min clearance %.1f mm at %.3f s ", mm(r.min_clearance_m), a.at.seconds()) +
             closest_details(a) +
             printf_format(" < %g x following distance %.1f mm = %.1f mm", fraction, mm(follow_m),
                           mm(fraction * follow_m)));
  for (std::size_t i = 0; i < r.legs.size(); ++i) {
    const LegResult& leg = r.legs[i];
    const std::string name =
        i < s.host.targets.size() ? leg_name(s, i) : printf_format("leg %zu", i);
    const double turn_limit = s.expect.max_follow_turn_deg_mean;
    if (leg.follow_cycles >= kSmoothnessMinCycles && leg.follow_turn_deg_mean > turn_limit)
      fail("max_follow_turn_deg_mean", "planner (contour following)", leg.end,
           leg.follow_turn_deg_mean, turn_limit, "deg",
           name + printf_format(
                      ": the commanded direction turned %.2f deg per command cycle on average "
                      "over %d cycles of following (worst %.1f deg at %.3f s) > %g deg",
                      leg.follow_turn_deg_mean, leg.follow_cycles, leg.follow_turn_deg_max,
                      leg.follow_turn_max_at.seconds(), turn_limit));
    const int loss_limit = s.expect.max_lost_contacts;
    if (loss_limit >= 0 && leg.lost_contacts > loss_limit) {
      // The loss that broke the bound, when its time was kept.
      const auto k = static_cast<std::size_t>(loss_limit);
      const SimTime t = k < leg.lost_contact_at.size() ? leg.lost_contact_at[k] : leg.end;
      const SimTime first = leg.lost_contact_at.empty() ? leg.end : leg.lost_contact_at.front();
      fail("max_lost_contacts", "planner (contour following)", t, leg.lost_contacts, loss_limit,
           "count",
           name + printf_format(
                      ": lost contact with the surface followed %d times (first at %.3f s; "
                      "loss %d at %.3f s) > %d",
                      leg.lost_contacts, first.seconds(), loss_limit + 1, t.seconds(), loss_limit));
    }
  }
  for (std::size_t i = 0; i < r.legs.size(); ++i) {
    const LegResult& leg = r.legs[i];
    const double limit = s.expect.max_tracking_error;
    if (!(limit > 0) || !(leg.tracking_error > limit)) continue;
    const std::string name =
        i < s.host.targets.size() ? leg_name(s, i) : printf_format("leg %zu", i);
    fail("max_tracking_error", "PUMA servo", leg.tracking_from, leg.tracking_error, limit, "",
         name +
             printf_format(": over %zu command cycles from %.3f s the arm moved %.2f deg where the "
                           "planner's commands asked for %.2f deg: an error of %.2f of the "
                           "commanded path > %g",
                           kTrackingCycles, leg.tracking_from.seconds(), leg.tracking_moved_deg,
                           leg.tracking_commanded_deg, leg.tracking_error, limit));
  }
  if (r.stale_adc_reads > 0)
    fail("adc_reads", "Senscon's sensor interface (ADC start)", r.first_stale_adc_read,
         static_cast<double>(r.stale_adc_reads), 0.0, "count",
         printf_format(
             "Senscon read the ADC byte %lld time(s) with no conversion finished since its "
             "start byte (first at %.3f s): the start bit did not start the ADC, and each "
             "such reading is an older conversion's",
             static_cast<long long>(r.stale_adc_reads), r.first_stale_adc_read.seconds()));
  const auto bus = [&](const CosimResult::BusCheck& c, const char* property, const char* component,
                       const char* what) {
    if (c.count == 0) return;
    fail(property, component, c.first, static_cast<double>(c.count), 0.0, "count",
         printf_format("%s %lld time(s), first at %.3f s: %s", what,
                       static_cast<long long>(c.count), c.first.seconds(), c.what.c_str()));
  };
  bus(r.adc_mismatch, "adc_codes", "ADC (output byte)",
      "the ADC's byte was more than 1 code from the conversion of the voltage it sampled");
  bus(r.select_mismatch, "select_bus", "select bus (mux address / module select)",
      "an ADC sample's latched module and pair differed from the poll table's entry");
  bus(r.double_latch, "command_latches", "PUMA command interface",
      "a PUMA command tick latched two commands");
  bus(r.command_mismatch, "command_latches", "PUMA command interface",
      "a PUMA command tick latched another command than the command register's");
  const auto clock = [&](const ClockWatch& c, const char* who, const scenario::ClockParams& p) {
    if (!(c.max_deviation_ppm > kClockToleranceppm)) return;
    fail("clock_drift", printf_format("%s clock", who), c.worst_at, c.max_deviation_ppm,
         kClockToleranceppm, "ppm",
         printf_format(
             "the %s's activations came %.6f ms apart at %.3f s where its %.6f ms clock at "
             "its stated drift %g ppm would give %.6f ms: %.0f ppm off, beyond the %g ppm "
             "a clock may drift unstated",
             who, c.worst_interval_s * 1e3, c.worst_at.seconds(), p.period.seconds() * 1e3,
             p.drift_ppm, c.nominal_s * 1e3, c.max_deviation_ppm, kClockToleranceppm));
  };
  clock(r.planner_clock, "Planner", s.computers.planner);
  clock(r.puma_clock, "PUMA", s.computers.puma);
  if (r.status.reason == RunStatus::kError)
    fail("run_error", r.status.component, r.status.time, kNaN, kNaN, "",
         printf_format("the run failed at %.3f s in %s: ", r.status.time.seconds(),
                       r.status.component.c_str()) +
             r.status.message);
  std::stable_sort(
      v.failures.begin(), v.failures.end(),
      [](const VerdictFailure& x, const VerdictFailure& y) { return x.time_s < y.time_s; });
  return v;
}

}  // namespace skinsim::scheduler
