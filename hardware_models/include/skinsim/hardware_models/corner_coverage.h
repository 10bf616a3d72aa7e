// Which obstacle corners a face of the skin protects (the dead zones' other side).
//
// Between two beams the uncovered wedge widens towards the skin, so a corner whose apex
// points at the face between two pairs comes closer than the following distance before
// any pair reads it there. The corner bench measures how close, with the product's optics:
// a row of pairs along y at the face's spacing, facing +x (LED and detector side by side
// as on the arm), and a wedge of white paper (calibration albedo) with its apex at height
// h above the row, at lateral offset u from a pair's site, its axis tilted by psi from the
// face normal. A follower holds the strongest pair at the reading of the calibration
// target at the following distance (the planner's 3 V reference); the wedge is held at
// the largest h at which some pair's coupling reaches that reading. A corner is protected
// when that h is at least the required clearance for every u across one spacing and
// every tilt up to max_tilt. The static bench is a lower bound on what a moving follower
// needs: lag, the approach and the lost-contact turn only take it closer.
#pragma once

#include <string>
#include <vector>

#include "skinsim/hardware_models/hardware_params.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/hardware_models/skin_layout.h"

namespace skinsim::hardware_models {

struct CornerBench {
  double spacing_m = 0.0363;        // between neighbouring pairs of the face
  double required_clearance_m = 0;  // the apex must stay at least this far
  double max_tilt_deg = 40;         // wedge axes from the face normal, both ways
  int lateral_samples = 7;          // offsets u in [0, spacing / 2] (the row is symmetric)
  int tilt_samples = 9;             // tilts in [-max_tilt, max_tilt]
};

// The held apex height (m) of one wedge: the largest h in (0, 3 x following distance] at
// which the strongest pair of the row reads at least the following-distance reading
// (0 when none does down to the skin). apex_deg is the corner's full angle.
double corner_held_height_m(const Optics& optics, const HardwareParams& hw, const CornerBench& b,
                            double apex_deg, double lateral_m, double tilt_deg);

struct CornerResult {
  double held_height_m = 0;  // the least over the offsets and tilts
  double lateral_m = 0;      // where it is least
  double tilt_deg = 0;
  bool protected_corner = false;  // held_height_m >= required_clearance_m
};

// The worst case of a corner of full angle apex_deg over the bench's offsets and tilts.
CornerResult corner_worst_case(const Optics& optics, const HardwareParams& hw, const CornerBench& b,
                               double apex_deg);

// corner_worst_case(...).protected_corner at a fraction of the cost: stops at the first
// offset and tilt that fails, and scans each only down to the required clearance.
bool corner_is_protected(const Optics& optics, const HardwareParams& hw, const CornerBench& b,
                         double apex_deg);

// The sharpest full corner angle (deg, to 0.5 deg) the face protects; 180 if even a flat
// wall (a 179 deg corner) is not protected, and the lower search bound when every corner
// down to it is.
double sharpest_protected_corner_deg(const Optics& optics, const HardwareParams& hw,
                                     const CornerBench& b, double min_deg = 10);

// The sharpest corner each link's faces protect (both faces of a link share its spacing;
// module 4's fans at the tips are not rows and are left out).
struct LinkCornerLimit {
  int link = 1;
  std::string name;  // "upper_arm", "forearm"
  double spacing_m = 0;
  double sharpest_deg = 0;
};
std::vector<LinkCornerLimit> link_corner_limits(const Optics& optics, const HardwareParams& hw,
                                                const SkinLayout& layout,
                                                double required_clearance_m);

}  // namespace skinsim::hardware_models
