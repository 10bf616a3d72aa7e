// Ceilings of a pair's own coupling (the light its LED sends back to its own detector): the
// largest pulse photocurrent a receiver can see, the settling bound's scope (docs/timing.md).
//
// Each ray of the bundle adds at most one hit's light rho w_i cos(gamma) cos(beta) / (pi r^2)
// (optics.h), counted only where the hit lies inside the detector's acceptance cone. A ray
// meets that cone (convex) along one stretch of its length, so a counted hit is at least
// r_i = the distance from the detector to that stretch away, whatever it hits; a surface
// kept at least `floor_m` from the detector is that far too. So obstacles give at most
// rho_obstacle sum_i w_i / (pi max(r_i, floor)^2) (cos <= 1); the arm's own links, which
// come nearer than any clearance (the links overlap at the elbow: module 4's tail pairs look
// along the upper arm), at most rho_arm w_i / (pi r_i^2) per ray. A ray meets one surface
// first: each ray adds at most the larger of the two.
#pragma once

#include <vector>

#include "skinsim/hardware_models/optics.h"
#include "skinsim/hardware_models/skin_layout.h"
#include "skinsim/models/arm_params.h"

namespace skinsim::hardware_models {

struct CouplingBound {
  std::vector<double> ray_r_m;  // per bundle ray: r_i (infinite: it can never be counted)
  std::vector<double> weights;  // the bundle's w_i
  double nearest_r_m = 0;       // min_i r_i
  // sum_i w_i / pi max(arm_albedo / r_i^2, obstacle_albedo / max(r_i, floor_m)^2): each ray
  // meets a link (which may come as near as r_i) or an obstacle (kept floor_m away) first.
  double ceiling_per_m2(double arm_albedo, double obstacle_albedo, double floor_m) const;
};

// The rays' r_i for one pair at its pose (LED and detector as the layout places them; the
// bundle turned about the LED axis as Optics::coupling turns it).
CouplingBound own_coupling_bound(const Optics& optics, const OrientedPoint& led,
                                 const OrientedPoint& detector);

// Per module, the largest ceiling_per_m2 of its pairs (their LED and detector sit rigidly on
// one link: the same at every pose), and the nearest r_i among them.
struct ModuleCeiling {
  double per_m2 = 0, nearest_r_m = 0;
  int pair = -1;  // the pair it is reached at
};
std::vector<ModuleCeiling> module_light_ceilings(const Optics& optics, const SkinLayout& layout,
                                                 const models::ArmGeometryParams& arm,
                                                 double arm_albedo, double obstacle_albedo,
                                                 double floor_m);

}  // namespace skinsim::hardware_models
