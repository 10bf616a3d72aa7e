// Check 2: dead zones of the skin at the following distance, against an absolute limit:
// the side of the calibration square (optics.calibration_size_in, 2 in), the smallest
// target the design is specified to detect (SYSTEM.md section 4). A dead zone wider than
// that lets such a target sit at the following distance in no pair's beam; the uncovered
// wedge between two beams widens towards the skin, so it can also come closer unseen.
// (`skinsim coverage` flags gaps wider than one sensor spacing: a limit that grows with a
// sparser layout.)
#include <string>

#include "skinsim/checks/consistency.h"
#include "skinsim/core/units.h"
#include "skinsim/hardware_models/skin_layout_coverage.h"

namespace skinsim::checks {

std::vector<Finding> check_coverage(const scenario::Scenario& s) {
  namespace hw = hardware_models;
  const hw::SkinLayout layout(s.hardware.layout, s.arm.geometry);
  const double d_m = units::in_to_m(s.hardware.optics.nominal_distance_in);
  const double limit_m = units::in_to_m(s.hardware.optics.calibration_size_in);
  const hw::CoverageReport r = hw::compute_coverage(layout, d_m);
  std::vector<Finding> out;
  for (const auto& face : r.faces) {
    int wide = 0;
    for (const auto& z : face.dead_zones) wide += z.width_m > limit_m ? 1 : 0;
    if (wide == 0) continue;
    Finding f;
    f.id = "coverage.dead-zone";
    f.component = "hardware.layout (" + face.name + ", module " + std::to_string(face.module) + ")";
    f.values = {{"widest_dead_zone", 1000.0 * face.max_gap_m, "mm"},
                {"limit", 1000.0 * limit_m, "mm"},
                {"following_distance", 1000.0 * d_m, "mm"},
                {"dead_zones_over_limit", static_cast<double>(wide), ""}};
    char b[200];
    std::snprintf(b, sizeof b,
                  "at the following distance (%.1f mm) the %s face has a dead zone %.1f mm wide, "
                  "wider than the %.1f mm calibration square: a target the design must detect "
                  "fits in it unseen",
                  1000.0 * d_m, face.name.c_str(), 1000.0 * face.max_gap_m, 1000.0 * limit_m);
    f.message = b;
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace skinsim::checks
