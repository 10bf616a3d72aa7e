// Interference bench: parameter checks, the facing pairs and their optical coupling
// (see interference.h).
#include <string>

#include "interference_internal.h"
#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"
#include "skinsim/hardware_models/interference.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/hardware_models/skin_layout.h"
#include "skinsim/models/world.h"

namespace skinsim::hardware_models {
namespace {

// What the schema guarantees of one module's own signal (keys_interference.cpp).
void validate_signal(const InterferenceSignalParams& s) {
  SKINSIM_INVARIANT(s.target_distance_in > 0.0 && s.target_size_in > 0.0 &&
                        s.target_albedo >= 0.0 && s.target_albedo <= 1.0 && s.photocurrent_a >= 0.0,
                    "interference signal: target distance and size > 0, albedo in [0, 1], "
                    "photocurrent >= 0");
}

// `pair` is -1 (auto) or a pair of `module`, a module of the layout.
void validate_pair(int module, int pair, const HardwareParams& hw) {
  SKINSIM_INVARIANT(
      module >= 0 && module < hw.layout.modules && module < static_cast<int>(hw.modules.size()),
      "interference: the victim and aggressor modules are modules of the layout");
  SKINSIM_INVARIANT(pair >= -1 && pair < hw.layout.pairs_per_module,
                    "interference: the victim and aggressor pairs are -1 (auto) or pairs");
}

}  // namespace

void validate_interference(const InterferenceParams& p, const HardwareParams& hw) {
  validate_pair(p.victim_module, p.victim_pair, hw);
  validate_pair(p.aggressor_module, p.aggressor_pair, hw);
  SKINSIM_INVARIANT(p.victim_module != p.aggressor_module,
                    "interference: victim and aggressor are different modules");
  SKINSIM_INVARIANT(p.coupling_scale >= 0.0 && p.foreign_photocurrent_a >= 0.0,
                    "interference.coupling_scale and foreign_photocurrent_a >= 0");
  validate_signal(p.victim_signal);
  validate_signal(p.aggressor_signal);
  SKINSIM_INVARIANT(
      p.settle >= SimTime::ns(0) && p.duration > p.settle && p.sample_period > SimTime::ns(0),
      "interference: 0 <= settle < duration, sample_period > 0");
  const double f_v = hw.modules[static_cast<std::size_t>(p.victim_module)].f0_hz;
  SKINSIM_INVARIANT(f_v + p.df_hz > 0.0, "interference: the aggressor's f0 (victim f0 + df) > 0");
  SKINSIM_INVARIANT(p.rates == RateSource::kDf || p.df_hz == 0.0,
                    "interference: df_hz is 0 when the rates come from the module table");
}

InterferenceGeometry detail::interference_geometry(const InterferenceParams& p,
                                                   const HardwareParams& hw,
                                                   const models::ArmParams& arm,
                                                   const models::WorldParams& world_params,
                                                   const Optics& optics) {
  validate_interference(p, hw);
  const SkinLayout layout(hw.layout, arm.geometry);
  models::World world(world_params, arm.geometry);
  const models::JointAngles q = models::from_degrees(p.theta1_deg, p.theta2_deg);
  InterferenceGeometry g;
  g.within_joint_limits = world.kinematics().within_limits(q);
  const int n = hw.layout.pairs_per_module;
  const int v0 = p.victim_pair < 0 ? 0 : p.victim_pair, v1 = p.victim_pair < 0 ? n : v0 + 1;
  const int a0 = p.aggressor_pair < 0 ? 0 : p.aggressor_pair,
            a1 = p.aggressor_pair < 0 ? n : a0 + 1;
  g.victim_pair = v0;
  g.aggressor_pair = a0;
  double best = -1.0;
  for (int vp = v0; vp < v1; ++vp) {
    const int det = layout.site(p.victim_module, vp).index;
    for (int ap = a0; ap < a1; ++ap) {
      std::vector<int> lit(static_cast<std::size_t>(hw.layout.modules), -1);
      lit[static_cast<std::size_t>(p.aggressor_module)] = ap;
      const Coupling c = foreign_couplings(optics, layout, world, q, det,
                                           lit)[static_cast<std::size_t>(p.aggressor_module)];
      if (c.total() > best) {
        best = c.total();
        g.victim_pair = vp;
        g.aggressor_pair = ap;
        g.coupling_direct_per_m2 = c.direct_per_m2;
        g.coupling_reflected_per_m2 = c.reflected_per_m2;
      }
    }
  }
  return g;
}

InterferenceGeometry interference_geometry(const InterferenceParams& p, const HardwareParams& hw,
                                           const models::ArmParams& arm,
                                           const models::WorldParams& world_params,
                                           std::uint64_t seed) {
  validate_interference(p, hw);  // before the bundle, as the bench checks
  return detail::interference_geometry(p, hw, arm, world_params,
                                       Optics(hw.optics, hw.layout, seed));
}

}  // namespace skinsim::hardware_models
