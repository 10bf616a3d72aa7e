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
    out.push_back(Contact{r->tangent.obstacle_normal, r->vs_v, i});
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
