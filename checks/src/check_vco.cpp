// Check 3: modules whose VCO rates are within the capture range the interference study
// measured (kVcoCaptureRangeHz, consistency.h) while the light of one reaches the other's
// detector. The light is the optics' foreign coupling (optics.h: direct line of sight
// plus one bounce off the links) in the arm's own geometry, no obstacles: every LED pair
// of one module into every detector pair of the other, both ways, at every elbow angle of
// the arm's range in kVcoScanStepDeg steps (theta1 moves the arm rigidly, so it does not
// change the light between its own modules). Light counts when the foreign pulse
// photocurrent reaches kForeignLightFloor of the lock threshold (1 count at equal rates).
// Only module pairs with close rates are scanned: none in the reference design. A module's
// rate is its f0 and, with vco_drift faults, every rate its drifts reach (docs/faults.md):
// two modules are close when those ranges come within the capture range.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "skinsim/checks/consistency.h"
#include "skinsim/core/units.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/hardware_models/optics_calibration.h"
#include "skinsim/hardware_models/receiver.h"
#include "skinsim/hardware_models/skin_layout.h"
#include "skinsim/models/world.h"

namespace skinsim::checks {
namespace {

namespace hw = hardware_models;

// The strongest light from module `from` into module `to` over the scan.
struct Light {
  double coupling_per_m2 = 0;
  double theta2_deg = 0;
  int led_pair = -1, detector_pair = -1;
};

// Elbow angles of the scan: the arm's range (one turn at most), both ends included.
std::vector<double> scan_angles(const models::ArmGeometryParams& g) {
  const double lo = std::max(g.theta2_min_deg, -180.0), hi = std::min(g.theta2_max_deg, 180.0);
  std::vector<double> out;
  const int n = static_cast<int>(std::floor((hi - lo) / kVcoScanStepDeg));
  for (int k = 0; k <= n; ++k) out.push_back(lo + k * kVcoScanStepDeg);
  if (out.empty() || out.back() < hi) out.push_back(hi);
  return out;
}

// Foreign pulse photocurrent per unit coupling over the victim's lock threshold.
double light_per_lock(const scenario::Scenario& s, const hw::Optics& optics, int victim) {
  const auto& o = s.hardware.optics;
  const double scale = hw::led_light_scale(s.hardware.receiver);
  if (o.responsivity_a == 0.0) {
    // Calibrated: the calibration square at the detection distance gives the lock threshold.
    const hw::BenchTarget t{units::in_to_m(o.detection_distance_in),
                            units::in_to_m(o.calibration_size_in), o.calibration_albedo, 0.0,
                            false};
    return scale / hw::bench_coupling(optics, s.hardware.layout, t).total();
  }
  hw::ReceiverParams rp = s.hardware.receiver;
  rp.calibration_ambient_a = o.ambient_dc_a;
  return o.responsivity_a * scale /
         hw::lock_threshold_photocurrent_a(rp,
                                           s.hardware.modules[static_cast<std::size_t>(victim)]);
}

}  // namespace

std::vector<Finding> check_vco_rates(const scenario::Scenario& s) {
  const auto& modules = s.hardware.modules;
  // Each module's lowest and highest rate over the run (its drifts add up).
  std::vector<double> lo, hi;
  for (const auto& m : modules) {
    lo.push_back(m.f0_hz);
    hi.push_back(m.f0_hz);
  }
  std::vector<double> down(modules.size(), 0.0), up(modules.size(), 0.0);
  for (const scenario::FaultParams& f : s.faults)
    if (f.kind == scenario::FaultKind::kVcoDrift && f.module >= 0 &&
        static_cast<std::size_t>(f.module) < modules.size())
      (f.offset_hz < 0 ? down : up)[static_cast<std::size_t>(f.module)] += f.offset_hz;
  for (std::size_t m = 0; m < modules.size(); ++m) {
    lo[m] += down[m];
    hi[m] += up[m];
  }
  // How close two modules' rates come.
  const auto gap = [&](std::size_t a, std::size_t b) {
    return std::max({0.0, lo[a] - hi[b], lo[b] - hi[a]});
  };
  std::vector<std::pair<int, int>> close;
  for (std::size_t a = 0; a < modules.size(); ++a)
    for (std::size_t b = a + 1; b < modules.size(); ++b)
      if (gap(a, b) <= kVcoCaptureRangeHz)
        close.emplace_back(static_cast<int>(a), static_cast<int>(b));
  if (close.empty()) return {};

  const hw::SkinLayout layout(s.hardware.layout, s.arm.geometry);
  const hw::Optics optics(s.hardware.optics, s.hardware.layout, s.sim.seed);
  models::WorldParams wp = s.world;
  wp.obstacles.clear();  // the arm's own light paths only
  models::World world(wp, s.arm.geometry);
  const hw::OpticsScene scene(world);
  hw::OpticsWorkspace workspace;
  const int n = layout.pairs_per_module();
  // light[from][to]: strongest coupling from module `from`'s LEDs into `to`'s detectors.
  std::vector<std::vector<Light>> light(modules.size(), std::vector<Light>(modules.size()));
  for (double t2 : scan_angles(s.arm.geometry)) {
    const models::JointAngles q = models::from_degrees(0.0, t2);
    world.set_arm_pose(q);
    const std::vector<hw::PairPose> poses = layout.poses(world.kinematics(), q);
    for (auto [a, b] : close)
      for (auto [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
        Light& best = light[static_cast<std::size_t>(from)][static_cast<std::size_t>(to)];
        for (int lp = 0; lp < n; ++lp)
          for (int dp = 0; dp < n; ++dp) {
            const auto& led = poses[static_cast<std::size_t>(layout.site(from, lp).index)].led;
            const auto& det = poses[static_cast<std::size_t>(layout.site(to, dp).index)].detector;
            const double c = optics.coupling(world, scene, workspace, led, det).total();
            if (c > best.coupling_per_m2) best = {c, t2, lp, dp};
          }
      }
  }

  std::vector<Finding> out;
  for (auto [a, b] : close) {
    // The stronger direction decides (the interference it causes is the larger).
    const Light& ab = light[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)];
    const Light& ba = light[static_cast<std::size_t>(b)][static_cast<std::size_t>(a)];
    const bool a_lights_b = ab.coupling_per_m2 * light_per_lock(s, optics, b) >=
                            ba.coupling_per_m2 * light_per_lock(s, optics, a);
    const int from = a_lights_b ? a : b, to = a_lights_b ? b : a;
    const Light& l = a_lights_b ? ab : ba;
    const double ratio = l.coupling_per_m2 * light_per_lock(s, optics, to);
    if (!(ratio >= kForeignLightFloor)) continue;
    const double df = gap(static_cast<std::size_t>(a), static_cast<std::size_t>(b));
    Finding f;
    f.id = "vco.rates-too-close";
    f.component =
        "hardware.modules[" + std::to_string(a) + "], hardware.modules[" + std::to_string(b) + "]";
    f.values = {{"df", df, "Hz"},
                {"capture_range", kVcoCaptureRangeHz, "Hz"},
                {"foreign_light_over_lock_threshold", ratio, ""},
                {"coupling", l.coupling_per_m2, "1/m^2"},
                {"theta2", l.theta2_deg, "deg"},
                {"led_pair", static_cast<double>(l.led_pair), ""},
                {"detector_pair", static_cast<double>(l.detector_pair), ""}};
    char b_[320];
    std::snprintf(
        b_, sizeof b_,
        "modules %d and %d run (or drift to) %.0f Hz apart, within the %.0f Hz capture range the "
        "interference study measured, and module %d's LED pair %d lights module %d's "
        "detector pair %d at %.3g times the lock threshold (elbow at %.0f deg): ",
        a, b, df, kVcoCaptureRangeHz, from, l.led_pair, to, l.detector_pair, ratio, l.theta2_deg);
    char effect[160];
    if (ratio >= kLockingLight)
      std::snprintf(effect, sizeof effect,
                    "the victim's PLL can lock onto that light and lose its own target");
    else
      std::snprintf(effect, sizeof effect,
                    "at equal rates that moves the victim's reading by about %.0f counts",
                    kCountsPerLockThreshold * ratio);
    f.message = std::string(b_) + effect;
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace skinsim::checks
