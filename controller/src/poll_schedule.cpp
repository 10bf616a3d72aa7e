// Poll schedule generation and the select byte.
#include "skinsim/controller/poll_schedule.h"

#include <cmath>
#include <string>

#include "skinsim/controller/sensor_site.h"
#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"

namespace skinsim::controller {

// bits 0-3 pair, 4-6 module, 7 start.
std::uint8_t select_byte(int module, int pair, bool start) {
  if (module < 0 || module >= kModules || pair < 0 || pair >= kPairsPerModule)
    throw InputError("select byte: module " + std::to_string(module) + " pair " +
                     std::to_string(pair) + " out of range (0..4, 0..15)");
  return static_cast<std::uint8_t>(pair | (module << 4) | (start ? 0x80 : 0));
}

// Inverse of select_byte.
SelectFields decode_select_byte(std::uint8_t byte) {
  return SelectFields{(byte >> 4) & 0x7, byte & 0xF, (byte & 0x80) != 0};
}

// The (module, pair) list of one poll, with select bytes and address-change flags.
std::vector<PollEntry> make_poll_schedule(const SensconParams& p) {
  std::vector<std::pair<int, int>> order;
  if (p.poll_order == PollOrder::kPairMajor) {
    for (int pair = 0; pair < kPairsPerModule; ++pair)
      for (int m = 0; m < kModules; ++m) order.emplace_back(m, pair);
  } else if (p.poll_order == PollOrder::kModuleMajor) {
    for (int m = 0; m < kModules; ++m)
      for (int pair = 0; pair < kPairsPerModule; ++pair) order.emplace_back(m, pair);
  } else {
    // What the schema guarantees (keys_controller.cpp).
    SKINSIM_INVARIANT(!p.custom_order.empty() && p.custom_order.size() % 2 == 0,
                      "senscon.custom_order: a non-empty list of (module, pair) pairs");
    for (std::size_t i = 0; i < p.custom_order.size(); i += 2) {
      const double m = p.custom_order[i], q = p.custom_order[i + 1];
      SKINSIM_INVARIANT(m == std::floor(m) && q == std::floor(q) && m >= 0 && m < kModules &&
                            q >= 0 && q < kPairsPerModule,
                        "senscon.custom_order: (module 0..4, pair 0..15) pairs");
      order.emplace_back(static_cast<int>(m), static_cast<int>(q));
    }
  }
  std::vector<PollEntry> out;
  out.reserve(order.size());
  int last_pair = -1;
  for (auto [m, q] : order) {
    out.push_back(PollEntry{m, q, select_byte(m, q), q != last_pair});
    last_pair = q;
  }
  return out;
}

}  // namespace skinsim::controller
