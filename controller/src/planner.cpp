// The Planner's step: shared memory -> contacts -> DPP -> command bytes.
#include "skinsim/controller/planner.h"

namespace skinsim::controller {

// Fresh, sensing records with a valid tangent.
std::vector<Contact> contacts_from_memory(const SharedMemory& mem, SimTime now,
                                          const PlannerParams& p) {
  std::vector<Contact> out;
  const SimTime max_age = SimTime::from_seconds(p.max_record_age_s);
  for (int i = 0; i < kPairs; ++i) {
    const PairRecord* r = mem.peek(i);
    if (!r || !r->sensing || !r->tangent.ok) continue;
    if (now - r->written_at > max_age) continue;
    // Only link 1's lever is the pair's own (s sin psi, whatever the pose); on link 2 the
    // row assumes a surface across the beam and the lever varies with theta2 (cause 13).
    const double lever = r->type == ContactType::kTypeI ? r->tangent.lever_m : 0.0;
    out.push_back(Contact{r->tangent.obstacle_normal, r->vs_v, i, lever});
  }
  return out;
}

PlannerStep planner_step(const Dpp& dpp, DppState& state, const Eigen::Vector2d& theta_rad,
                         const SharedMemory& mem, SimTime now) {
  PlannerStep out;
  const std::vector<Contact> contacts = contacts_from_memory(mem, now, dpp.params());
  out.contacts = static_cast<int>(contacts.size());
  out.dpp = dpp.update(state, theta_rad, contacts);
  out.bytes = velocity_bytes(out.dpp.direction,
                             out.dpp.speed_fraction * dpp.params().max_speed_deg_s, dpp.params());
  return out;
}

}  // namespace skinsim::controller
